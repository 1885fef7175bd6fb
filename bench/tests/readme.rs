//! docs/bench/README.md's benchmark block is what `candela bench --readme docs/bench/README.md`
//! wrote: the committed run's targets, its plot and its adapter.

const README: &str = include_str!("../../docs/bench/README.md");

#[test]
fn the_benchmark_block_is_the_committed_runs_and_names_its_adapter() {
    let (begin, end) = (candela_bench::README_BEGIN, candela_bench::README_END);
    let block = README
        .split_once(begin)
        .and_then(|(_, rest)| rest.split_once(end))
        .map(|(block, _)| block)
        .expect("docs/bench/README.md has the benchmark block");
    assert!(block.contains("On **llvmpipe"), "{block}");
    let full = include_str!("../../docs/bench/llvmpipe-vulkan.md");
    assert!(full.contains("# candela benchmarks: llvmpipe"));
    // The targets come from the same run as the committed tables.
    let targets: Vec<&str> = block
        .lines()
        .filter(|l| l.starts_with("| "))
        .take(10)
        .collect();
    assert!(targets.len() == 10 && targets[0].starts_with("| target |"));
    for line in targets {
        assert!(
            full.contains(line),
            "{line} is not in docs/bench/llvmpipe-vulkan.md"
        );
    }
    assert!(block.contains("](llvmpipe-vulkan.png)"));
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    assert!(root.join("docs/bench/llvmpipe-vulkan.png").is_file());
}
