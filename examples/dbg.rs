fn main() {
    let gpu = candela::gpu::Gpu::new().unwrap();
    for case in candela::verify::cases() {
        let r = candela::verify::run_case(&gpu, &case, 100000, 1).unwrap();
        println!("{}: {:?}", r.function, r.worst);
    }
}
