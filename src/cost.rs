//! What a shader costs in naga IR, per entry point: expressions, statements, math functions by
//! kind, the functions it reaches and the struct members it reads. A count without a GPU that
//! shows what a variant saves, and what the structural tests check.

use std::collections::{BTreeMap, BTreeSet};

use naga::{Block, Expression, Function, Handle, Module, Statement, TypeInner};

use crate::Composed;

/// The IR an entry point runs: its own function plus, at each call, the callee's cost again (as
/// if inlined, which is what the GPU compiler does), so a function called three times counts three
/// times.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Cost {
    /// Expressions, summed over the reached functions.
    pub expressions: usize,
    /// Statements (blocks, branches and loops included), summed over the reached functions.
    pub statements: usize,
    /// Math built-ins by name (`Pow`, `Dot`, `InverseSqrt`, ...), with their counts.
    pub math: BTreeMap<String, usize>,
    /// The reached functions, by module path (`candela::specular::phong`).
    pub functions: BTreeSet<String>,
    /// Struct members read, as `Struct.member` with struct names as module paths and their counts.
    pub member_reads: BTreeMap<String, usize>,
}

impl Cost {
    /// How many math built-ins of any kind.
    pub fn math_total(&self) -> usize {
        self.math.values().sum()
    }

    /// How many times the math built-in `name` (as naga calls it: `Pow`, `Reflect`) appears.
    pub fn math_count(&self, name: &str) -> usize {
        self.math.get(name).copied().unwrap_or(0)
    }

    /// Whether the function whose module path ends with `name` is reached.
    pub fn reaches(&self, name: &str) -> bool {
        self.functions.iter().any(|f| f.ends_with(name))
    }

    /// How many reads of members called `member` of structs whose module path ends with
    /// `strukt` (e.g. `("Material", "diffuse")`).
    pub fn reads(&self, strukt: &str, member: &str) -> usize {
        self.member_reads
            .iter()
            .filter(|(k, _)| {
                k.rsplit_once('.')
                    .is_some_and(|(s, m)| s.ends_with(strukt) && m == member)
            })
            .map(|(_, n)| n)
            .sum()
    }
}

/// The cost of the entry point `name`, or `None` if the module has no such entry point.
pub fn entry_point(composed: &Composed, name: &str) -> Option<Cost> {
    let module = &composed.module;
    let index = module.entry_points.iter().position(|e| e.name == name)?;
    let mut cost = Cost::default();
    let info = composed.info.get_entry_point(index);
    add_function(
        module,
        &module.entry_points[index].function,
        info,
        composed,
        &mut cost,
    );
    Some(cost)
}

fn add_function(
    module: &Module,
    function: &Function,
    info: &naga::valid::FunctionInfo,
    composed: &Composed,
    cost: &mut Cost,
) {
    cost.expressions += function.expressions.len();
    for (_, expression) in function.expressions.iter() {
        match expression {
            Expression::Math { fun, .. } => {
                *cost.math.entry(format!("{fun:?}")).or_default() += 1;
            }
            Expression::AccessIndex { base, index } => {
                let ty = info[*base].ty.inner_with(&module.types);
                let ty = match ty {
                    TypeInner::Pointer { base, .. } => &module.types[*base].inner,
                    other => other,
                };
                if let TypeInner::Struct { members, .. } = ty {
                    let strukt = struct_name(module, ty).unwrap_or_default();
                    if let Some(member) = members.get(*index as usize).and_then(|m| m.name.clone())
                    {
                        *cost
                            .member_reads
                            .entry(format!("{strukt}.{member}"))
                            .or_default() += 1;
                    }
                }
            }
            _ => {}
        }
    }
    let mut calls = Vec::new();
    count_block(&function.body, &mut cost.statements, &mut calls);
    // WGSL forbids recursion, so the call graph is acyclic and this ends.
    for callee in calls {
        let f = &module.functions[callee];
        let name = f.name.clone().unwrap_or_default();
        cost.functions.insert(crate::compose::item_path(&name));
        add_function(module, f, &composed.info[callee], composed, cost);
    }
}

fn struct_name(module: &Module, inner: &TypeInner) -> Option<String> {
    module
        .types
        .iter()
        .find(|(_, t)| &t.inner == inner)
        .and_then(|(_, t)| t.name.as_deref().map(crate::compose::item_path))
}

fn count_block(block: &Block, statements: &mut usize, calls: &mut Vec<Handle<Function>>) {
    for statement in block.iter() {
        *statements += 1;
        match statement {
            Statement::Block(b) => count_block(b, statements, calls),
            Statement::If { accept, reject, .. } => {
                count_block(accept, statements, calls);
                count_block(reject, statements, calls);
            }
            Statement::Switch { cases, .. } => {
                for case in cases {
                    count_block(&case.body, statements, calls);
                }
            }
            Statement::Loop {
                body, continuing, ..
            } => {
                count_block(body, statements, calls);
                count_block(continuing, statements, calls);
            }
            Statement::Call { function, .. } => calls.push(*function),
            _ => {}
        }
    }
}

/// The header of [`table_row`]'s markdown table.
pub const TABLE_HEADER: &str = "| variant | vertex expr | vertex stmt | fragment expr | fragment stmt | math built-ins (both stages) |\n|---|---:|---:|---:|---:|---|";

/// One markdown row: the variant's name, each stage's expressions and statements, and its math
/// built-ins by kind with their counts.
pub fn table_row(name: &str, composed: &Composed) -> String {
    let vs = entry_point(composed, "vs_main").unwrap_or_default();
    let fs = entry_point(composed, "fs_main").unwrap_or_default();
    let mut math = vs.math.clone();
    for (k, n) in &fs.math {
        *math.entry(k.clone()).or_default() += n;
    }
    let math: Vec<String> = math.iter().map(|(k, n)| format!("{k} {n}")).collect();
    format!(
        "| `{name}` | {} | {} | {} | {} | {} |",
        vs.expressions,
        vs.statements,
        fs.expressions,
        fs.statements,
        if math.is_empty() {
            "none".to_string()
        } else {
            math.join(", ")
        }
    )
}
