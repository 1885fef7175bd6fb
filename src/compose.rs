//! Turning a user's top-level WGSL, with candela imports and shader defs, into a validated module.

use std::collections::{BTreeSet, HashMap, HashSet};
use std::sync::LazyLock;

use naga_oil::compose::comment_strip_iter::CommentReplaceExt;
use naga_oil::compose::parse_imports::{parse_imports, substitute_identifiers};
use naga_oil::compose::preprocess::Preprocessor;
use naga_oil::compose::{
    Composer, NagaModuleDescriptor, ShaderDefValue, ShaderType, get_preprocessor_data,
};

use crate::{Error, defs, modules};

/// A composed and validated shader: naga's IR for `wgpu::ShaderSource::Naga`, its analysis, and
/// the same module as WGSL text for any wgpu version or a browser.
///
/// The text comes in two forms. [`wgsl`](Self::wgsl) is for people and other tools: valid WGSL
/// whose names read as in the modules (`shade`, or `candela_phong_shade` where two modules' names
/// would clash; see [`undecorate`]). [`wgsl_decorated`](Self::wgsl_decorated) keeps naga_oil's
/// decorated names (`shadeX_naga_oil_mod_X...X`), which are also the names in
/// [`module`](Self::module): an `override` constant declared in a module is set by that name when
/// a pipeline is built from the naga module, and naga_oil's own reports use it.
///
/// ```
/// let mut shaders = candela::Shaders::new()?;
/// let composed = shaders.compose("lambert.wgsl", "#import candela::diffuse::lambert\n\
///     @fragment fn fs(@location(0) n: vec3<f32>) -> @location(0) vec4<f32> {\n\
///         return vec4<f32>(lambert(n, vec3<f32>(0.0, 0.0, 1.0)));\n}\n", &[])?;
/// assert!(composed.wgsl.contains("fn lambert("));
/// assert!(composed.wgsl_decorated.contains("fn lambertX_naga_oil_mod_X"));
/// // The readable text stands on its own: naga (or wgpu, or a browser) takes it as it is.
/// assert!(naga::front::wgsl::parse_str(&composed.wgsl).is_ok());
/// # Ok::<(), candela::Error>(())
/// ```
#[derive(Debug)]
pub struct Composed {
    /// The composed module, with naga_oil's decorated names.
    pub module: naga::Module,
    /// naga's validation result for it (needed to write it out in any back end).
    pub info: naga::valid::ModuleInfo,
    /// The module written out as valid WGSL with readable names: what `candela compose` prints,
    /// what to paste into another project, and what to snapshot.
    pub wgsl: String,
    /// The module written out as naga_oil names it: the same text with every imported item's name
    /// decorated with its module (`candela compose --decorated`).
    pub wgsl_decorated: String,
}

/// A naga_oil [`Composer`] with every candela module registered, kept for reuse: building a
/// composer sets up its regexes (milliseconds), so make one and compose many shaders with it.
pub struct Shaders {
    composer: Composer,
    /// Sources of modules added through [`Shaders::add_module`], scanned for the defs they test.
    extra_sources: Vec<String>,
    /// Each module's own items, by import path, found on first need: the names naga_oil lets a
    /// shader import from it.
    exports: HashMap<String, Exports>,
}

/// One module's items under each combination of the defs that can change them.
struct Exports {
    /// The defs tested by the module's source and the sources of the modules it imports.
    tested: BTreeSet<String>,
    /// Its items, sorted, under those of the defs that are set, sorted by name; `None` where
    /// naga_oil cannot compose the module on its own with them.
    by_defs: HashMap<Vec<(String, ShaderDefValue)>, Option<Vec<String>>>,
}

/// A module's item named in a shader, by an `#import` (`#import candela::phong::shade`) or by
/// the code (`m::shade` after `#import candela::phong as m`), and the line, from 1.
struct ItemRef {
    line: usize,
    module: String,
    item: String,
}

/// naga_oil's preprocessor, shared: building its regexes costs milliseconds.
static PREPROCESSOR: LazyLock<Preprocessor> = LazyLock::new(Preprocessor::default);

/// What stands in for an import statement when finding which lines the defs compose: an
/// ordinary line, which the preprocessor keeps where it is active and blanks where it is not.
const IMPORT_MARKER: &str = "candela_import";

impl Shaders {
    /// A composer with candela's modules registered.
    pub fn new() -> Result<Self, Error> {
        let mut composer = Composer::default();
        modules::register(&mut composer)?;
        Ok(Self {
            composer,
            extra_sources: Vec::new(),
            exports: HashMap::new(),
        })
    }

    /// The underlying composer, to add modules of your own or compose with naga_oil directly.
    pub fn composer(&mut self) -> &mut Composer {
        // Modules may be added, replaced or removed through it.
        self.exports.clear();
        &mut self.composer
    }

    /// Adds a composable module of your own (it must start with `#define_import_path`), so that
    /// shaders composed here can import it next to candela's. Its imports must name modules
    /// already registered, as in [`Shaders::compose`].
    ///
    /// An item it imports or uses that its module does not have is [`Error::UnknownImportItem`],
    /// checked on the lines that compose without defs.
    pub fn add_module(&mut self, file_path: &str, source: &str) -> Result<(), Error> {
        self.check_imports(file_path, source)?;
        let no_defs = HashMap::new();
        if let Some(refs) = self.item_refs(source, &no_defs) {
            self.check_items(file_path, refs.iter(), &no_defs)?;
        }
        // A module added again replaces the old one, and naga_oil drops the modules that import it.
        self.exports.clear();
        let added = self
            .composer
            .add_composable_module(naga_oil::compose::ComposableModuleDescriptor {
                source,
                file_path,
                ..Default::default()
            })
            .map(|_| ());
        added.map_err(|e| Error::Compose {
            message: e.emit_to_string(&self.composer),
        })?;
        self.extra_sources.push(source.to_string());
        Ok(())
    }

    /// Composes `source` (a top-level WGSL shader that may `#import candela::...`) with the given
    /// shader defs, validates it, and writes it back out as WGSL.
    ///
    /// A def that neither the shader nor any module tests for is refused as
    /// [`Error::UnknownShaderDef`]: naga_oil would ignore it silently, hiding a typo. Syntax,
    /// import and type errors come back as [`Error::Compose`] with naga_oil's file-and-line report.
    /// An `#import` of a module that is not registered is [`Error::UnknownImport`] even where
    /// nothing uses it (naga_oil would accept it): it is a typo or a module not added yet.
    /// Likewise an item that a registered module does not have, imported (`#import
    /// candela::phong::nope`, `#import candela::phong::{shade, nope}`) or used through its module
    /// (`m::nope` after `#import candela::phong as m`), is [`Error::UnknownImportItem`] with the
    /// module's items, on every line that the defs compose.
    ///
    /// Where the defs make one of candela's uniforms larger than WebGPU's default 64 KiB binding
    /// (`CANDELA_POINT_LIGHTS = 1000`), the shader is [`Error::UniformTooLarge`]: its pipeline
    /// could not be created with the default limits.
    ///
    /// ```
    /// let mut shaders = candela::Shaders::new()?;
    /// let e = shaders.compose("mine.wgsl", "#import candela::phongg::shade\n", &[]).unwrap_err();
    /// assert!(e.to_string().starts_with("mine.wgsl:1: "));
    /// # Ok::<(), candela::Error>(())
    /// ```
    pub fn compose(
        &mut self,
        file_path: &str,
        source: &str,
        defs: &[(String, ShaderDefValue)],
    ) -> Result<Composed, Error> {
        self.check_imports(file_path, source)?;
        let known = self.defs_tested(source);
        if let Some((name, _)) = defs.iter().find(|(name, _)| !known.contains(name)) {
            return Err(Error::UnknownShaderDef {
                name: name.clone(),
                known: known.into_iter().collect(),
            });
        }
        let defs: HashMap<String, ShaderDefValue> = defs.iter().cloned().collect();
        let module = self.composer.make_naga_module(NagaModuleDescriptor {
            source,
            file_path,
            shader_type: ShaderType::Wgsl,
            shader_defs: defs.clone(),
            additional_imports: &[],
        });
        let module = match module {
            Ok(module) => module,
            Err(e) => {
                let message = e.emit_to_string(&self.composer);
                // A missing item that the code uses is one cause of naga_oil's "no definition in
                // scope": name it with the module's items rather than as an unknown identifier.
                if let Some(refs) = self.item_refs(source, &defs) {
                    self.check_items(file_path, refs.iter(), &defs)?;
                }
                return Err(Error::Compose { message });
            }
        };
        self.check_unused_items(file_path, source, &module, &defs)?;
        let composed = validate(file_path, module)?;
        check_uniform_sizes(file_path, &composed.module, &|name| {
            Decorated::parse(name).and_then(|d| Some((d.owner?, d.name.to_string())))
        })?;
        Ok(composed)
    }

    /// After a compose that succeeded, refuses an imported item that its module does not have.
    /// naga_oil looked up every item the code uses, or it would have failed, and those are in
    /// `composed`; it never looks up an imported item that nothing uses. So only imported items
    /// missing from `composed` are looked up, and only the lines of those that turn out missing
    /// are preprocessed to see whether the defs compose them: a compose that imports nothing
    /// amiss costs no more than reading its import lines.
    fn check_unused_items(
        &mut self,
        file_path: &str,
        source: &str,
        composed: &naga::Module,
        defs: &HashMap<String, ShaderDefValue>,
    ) -> Result<(), Error> {
        let (lines, statements) = import_statements(source);
        let imported = self.imported_items(&lines, &statements, |_| true);
        if imported.is_empty() {
            return Ok(());
        }
        let present: HashSet<(String, String)> = module_items(composed)
            .filter_map(Decorated::parse)
            .filter_map(|d| Some((d.owner?, d.name.to_string())))
            .collect();
        let mut missing = Vec::new();
        for r in imported {
            if present.contains(&(r.module.clone(), r.item.clone())) {
                continue;
            }
            if self
                .exports(&r.module, defs)
                .is_some_and(|items| !items.contains(&r.item))
            {
                missing.push(r);
            }
        }
        if missing.is_empty() {
            return Ok(());
        }
        let Some(active) = active_lines(source, &lines, &statements, defs) else {
            return Ok(());
        };
        let active = missing.iter().filter(|r| active[r.line - 1]);
        self.check_items(file_path, active, defs)
    }

    /// The items named by `#import`s of a registered module's item, in line order, from the
    /// statements for which `keep` holds (given each statement's first line, from 0).
    fn imported_items(
        &self,
        lines: &[String],
        statements: &[(usize, usize)],
        keep: impl Fn(usize) -> bool,
    ) -> Vec<ItemRef> {
        let mut refs = Vec::new();
        for &(first, end) in statements.iter().filter(|s| keep(s.0)) {
            let text = lines[first..end].join("\n") + "\n";
            let mut imported = Default::default();
            if parse_imports(&text, &mut imported).is_err() {
                continue;
            }
            for path in imported.values().flatten() {
                if let Some((module, item)) = path.rsplit_once("::")
                    && self.composer.contains_module(module)
                    && !self.is_module_or_prefix(path)
                {
                    refs.push(ItemRef {
                        line: first + 1,
                        module: module.to_string(),
                        item: item.to_string(),
                    });
                }
            }
        }
        refs
    }

    /// The item references of `source` on the lines that `defs` compose, in line order: each
    /// item named by an `#import` of a registered module's item, and each item of a registered
    /// module that the code names through an import (`m::nope`, or `nope` after `#import
    /// a::b::nope`), resolved as naga_oil resolves names. `None` where naga_oil's preprocessor
    /// cannot take `source` with these defs: naga_oil reports that when composing.
    fn item_refs(
        &self,
        source: &str,
        defs: &HashMap<String, ShaderDefValue>,
    ) -> Option<Vec<ItemRef>> {
        let (lines, statements) = import_statements(source);
        let active = active_lines(source, &lines, &statements, defs)?;
        let mut refs = self.imported_items(&lines, &statements, |first| active[first]);
        let mut declared = Default::default();
        let mut statements = statements.iter().peekable();
        let mut i = 0;
        while i < lines.len() {
            if let Some(&&(first, end)) = statements.peek().filter(|s| s.0 == i) {
                statements.next();
                i = end;
                // Into the names in scope for the lines after it, as naga_oil reads it.
                if active[first] {
                    let text = lines[first..end].join("\n") + "\n";
                    let _ = parse_imports(&text, &mut declared);
                }
                continue;
            }
            // The names as naga_oil decorates them: each names its module and its item.
            let resolved = active[i]
                .then(|| {
                    substitute_identifiers(&lines[i], 0, &declared, &mut Default::default(), true)
                        .ok()
                })
                .flatten()
                .unwrap_or_default();
            for word in resolved.split(|c: char| !(c.is_alphanumeric() || c == '_')) {
                let Some(d) = Decorated::parse(word) else {
                    continue;
                };
                if let Some(module) = d.owner.filter(|m| self.composer.contains_module(m))
                    && d.overrides.is_none()
                {
                    refs.push(ItemRef {
                        line: i + 1,
                        module,
                        item: d.name.to_string(),
                    });
                }
            }
            i += 1;
        }
        refs.sort_by_key(|r| r.line);
        Some(refs)
    }

    /// Whether `path` is a registered module or the start of one (`candela`).
    fn is_module_or_prefix(&self, path: &str) -> bool {
        self.composer.contains_module(path)
            || self.composer.module_sets.keys().any(|m| {
                m.strip_prefix(path)
                    .is_some_and(|rest| rest.starts_with("::"))
            })
    }

    /// Refuses the first of `refs` whose module, under `defs`, has no such item.
    fn check_items<'a>(
        &mut self,
        file_path: &str,
        refs: impl Iterator<Item = &'a ItemRef>,
        defs: &HashMap<String, ShaderDefValue>,
    ) -> Result<(), Error> {
        for r in refs {
            let Some(items) = self.exports(&r.module, defs) else {
                continue;
            };
            if !items.contains(&r.item) {
                return Err(Error::UnknownImportItem {
                    file: file_path.to_string(),
                    line: r.line,
                    module: r.module.clone(),
                    item: r.item.clone(),
                    items: items.to_vec(),
                });
            }
        }
        Ok(())
    }

    /// The items `module` declares under `defs`, sorted: what naga_oil lets a shader import
    /// from it. naga_oil keeps them to itself, so the module's source is composed here as a
    /// top-level shader, where its own items keep their names and everything it imports is
    /// decorated. `None` where that fails (a def it needs is not given, say).
    fn exports(
        &mut self,
        module: &str,
        defs: &HashMap<String, ShaderDefValue>,
    ) -> Option<&[String]> {
        let set = self.composer.module_sets.get(module)?;
        if !self.exports.contains_key(module) {
            let exports = Exports {
                tested: self.defs_reaching(module),
                by_defs: HashMap::new(),
            };
            self.exports.insert(module.to_string(), exports);
        }
        // Only the defs that the module and its imports test change what it declares.
        let tested = &self.exports[module].tested;
        let mut key: Vec<(String, ShaderDefValue)> = defs
            .iter()
            .chain(&set.shader_defs)
            .filter(|(name, _)| tested.contains(*name))
            .map(|(name, value)| (name.clone(), *value))
            .collect();
        key.sort_by(|a, b| a.0.cmp(&b.0));
        if !self.exports[module].by_defs.contains_key(&key) {
            let source = set.sanitized_source.clone();
            let composed = self.composer.make_naga_module(NagaModuleDescriptor {
                source: &source,
                file_path: module,
                shader_type: ShaderType::Wgsl,
                shader_defs: key.iter().cloned().collect(),
                additional_imports: &[],
            });
            let items = composed.ok().map(|m| own_items(&m));
            let by_defs = &mut self.exports.get_mut(module)?.by_defs;
            by_defs.insert(key.clone(), items);
        }
        self.exports[module].by_defs[&key].as_deref()
    }

    /// Every def tested by `module`'s source and the sources of the modules it imports.
    fn defs_reaching(&self, module: &str) -> BTreeSet<String> {
        let mut defs = BTreeSet::new();
        let mut seen = HashSet::new();
        let mut pending = vec![module.to_string()];
        while let Some(name) = pending.pop() {
            if !seen.insert(name.clone()) {
                continue;
            }
            let Some(set) = self.composer.module_sets.get(&name) else {
                continue;
            };
            modules::collect_defs(&set.sanitized_source, &mut defs);
            pending.extend(
                get_preprocessor_data(&set.sanitized_source)
                    .1
                    .into_iter()
                    .map(|import| import.import),
            );
        }
        defs
    }

    /// Refuses an `#import` in `source` whose path is not a registered module, an item of one
    /// (`candela::phong::shade`), or a prefix of one (`candela`, used as `candela::phong::shade`).
    /// Every `#import` line counts, under an `#ifdef` or not: which defs a caller sets must not
    /// decide whether a misspelt module is noticed.
    fn check_imports(&self, file_path: &str, source: &str) -> Result<(), Error> {
        let registered = |path: &str| {
            self.is_module_or_prefix(path)
                || path
                    .rsplit_once("::")
                    .is_some_and(|(module, _)| self.composer.contains_module(module))
        };
        let (lines, statements) = import_statements(source);
        for (first, end) in statements {
            let text = lines[first..end].join("\n") + "\n";
            let mut declared = Default::default();
            // A malformed import is naga_oil's to report, with its position.
            if parse_imports(&text, &mut declared).is_err() {
                continue;
            }
            let unknown = declared
                .values()
                .flatten()
                .find(|path: &&String| !registered(path.as_str()));
            if let Some(path) = unknown {
                let mut known: Vec<String> = self.composer.module_sets.keys().cloned().collect();
                known.sort();
                return Err(Error::UnknownImport {
                    file: file_path.to_string(),
                    line: first + 1,
                    path: path.clone(),
                    known,
                });
            }
        }
        Ok(())
    }

    /// Every shader def tested by an `#ifdef`, `#ifndef` or `#if` in `source` or a registered module.
    pub fn defs_tested(&self, source: &str) -> BTreeSet<String> {
        let mut defs = BTreeSet::new();
        let sources = modules::MODULES
            .iter()
            .map(|m| m.source)
            .chain(self.extra_sources.iter().map(String::as_str))
            .chain(std::iter::once(source));
        for text in sources {
            modules::collect_defs(text, &mut defs);
        }
        defs
    }
}

/// Validates a composed module and writes it out as WGSL, both readable and decorated (see
/// [`Composed`]). Turning the names readable takes about 0.15 ms for a pipeline variant, against
/// about 2.3 ms for composing and compacting it.
///
/// The readable text is not parsed again here (0.7 ms a variant, on the path where variants are
/// composed for a scene): the tests parse and validate it for every kernel and every pipeline
/// variant, as a project that pasted it would.
pub fn validate(file_path: &str, module: naga::Module) -> Result<Composed, Error> {
    let mut validator = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    );
    let info = validator.validate(&module).map_err(|e| Error::Validation {
        file: file_path.to_string(),
        message: error_chain(&e),
    })?;
    let wgsl_decorated = naga::back::wgsl::write_string(
        &module,
        &info,
        naga::back::wgsl::WriterFlags::EXPLICIT_TYPES,
    )
    .map_err(|e| Error::Validation {
        file: file_path.to_string(),
        message: format!("cannot write WGSL: {e}"),
    })?;
    let wgsl = undecorate(&wgsl_decorated);
    Ok(Composed {
        module,
        info,
        wgsl,
        wgsl_decorated,
    })
}

const DECORATION_PRE: &str = "X_naga_oil_mod_X";
const OVERRIDE_PRE: &str = "X_naga_oil_vrt_X";

/// naga_oil's decorated WGSL made readable and still valid: each decorated identifier
/// (`shadeX_naga_oil_mod_XMNQW4ZDFNRQTUOTQNBXW4ZY`) becomes its plain name (`shade`) where that
/// is unambiguous in the whole text, and otherwise its module path joined by `_`
/// (`candela_phong_shade`, with a `_2`, `_3`, ... suffix if even that is taken).
///
/// A plain name is ambiguous when another module's decorated identifier has it too, when the
/// text already uses it undecorated (a local, an argument, an entry point), or when it is a WGSL
/// keyword, reserved word or predeclared name (`reflect`, `vec3`, ...) whose meaning it would
/// change. Struct members and swizzles live in their own namespace and take no part. An override
/// of a naga_oil `virtual fn` (`X_naga_oil_vrt_X...`) reads as its plain name or, where
/// ambiguous, as the overridden function's path with `_override`.
///
/// [`Shaders::compose`] and [`validate`] already give this form as [`Composed::wgsl`]; this is
/// for text written from a module composed with naga_oil directly. Text without decorations comes
/// back unchanged.
///
/// ```
/// let decorated = naga_oil::compose::Composer::decorated_name(Some("candela::phong"), "shade");
/// let text = format!("fn {decorated}() -> f32 {{ return 1.0; }}\nfn f() -> f32 {{ return {decorated}(); }}");
/// assert_eq!(
///     candela::undecorate(&text),
///     "fn shade() -> f32 { return 1.0; }\nfn f() -> f32 { return shade(); }"
/// );
/// ```
pub fn undecorate(wgsl: &str) -> String {
    let idents = identifiers(wgsl);
    // Each distinct identifier once: undecorated ones are taken as they are, decorated ones are
    // taken apart to be named below.
    let mut taken: HashSet<&str> = HashSet::new();
    let mut decorated: Vec<(&str, Decorated)> = Vec::new();
    let mut index: HashMap<&str, usize> = HashMap::new();
    for ident in idents.iter().filter(|i| !i.member) {
        let text = &wgsl[ident.start..ident.end];
        if taken.contains(text) || index.contains_key(text) {
            continue;
        }
        match Decorated::parse(text) {
            Some(d) => {
                index.insert(text, decorated.len());
                decorated.push((text, d));
            }
            None => {
                taken.insert(text);
            }
        }
    }
    if decorated.is_empty() {
        return wgsl.to_string();
    }
    let mut sharing: HashMap<&str, usize> = HashMap::new();
    for (_, d) in &decorated {
        *sharing.entry(d.name).or_default() += 1;
    }
    let mut names: Vec<Option<String>> = decorated
        .iter()
        .map(|(_, d)| {
            let plain = sharing[d.name] == 1 && !taken.contains(d.name) && !reserved(d.name);
            plain.then(|| d.name.to_string())
        })
        .collect();
    let mut assigned: HashSet<String> = names.iter().flatten().cloned().collect();
    for ((_, d), name) in decorated.iter().zip(names.iter_mut()) {
        if name.is_some() {
            continue;
        }
        let base = d.qualified();
        let mut candidate = base.clone();
        let mut n = 2;
        while taken.contains(candidate.as_str())
            || assigned.contains(&candidate)
            || reserved(&candidate)
        {
            candidate = format!("{base}_{n}");
            n += 1;
        }
        assigned.insert(candidate.clone());
        *name = Some(candidate);
    }
    let mut out = String::with_capacity(wgsl.len());
    let mut at = 0;
    for ident in idents.iter().filter(|i| !i.member) {
        let found = index.get(&wgsl[ident.start..ident.end]);
        if let Some(name) = found.and_then(|&i| names[i].as_deref()) {
            out.push_str(&wgsl[at..ident.start]);
            out.push_str(name);
            at = ident.end;
        }
    }
    out.push_str(&wgsl[at..]);
    out
}

/// The module path of one identifier as naga_oil decorated it: `candela::phong::shade` for
/// `shadeX_naga_oil_mod_X...X`, the identifier itself if it is not decorated. For naming items in
/// reports such as [`crate::cost::Cost`], not for WGSL.
pub(crate) fn item_path(ident: &str) -> String {
    match Decorated::parse(ident) {
        Some(d) => {
            let mut path = String::new();
            for module in d.owner.iter().chain(d.overrides.iter()) {
                path.push_str(module);
                path.push_str("::");
            }
            path.push_str(d.name);
            path
        }
        None => ident.to_string(),
    }
}

/// A decorated identifier taken apart: `name`, then optionally `X_naga_oil_vrt_X<target>X` (an
/// override of `target::name`), then optionally `X_naga_oil_mod_X<owner>X` (declared in `owner`),
/// each module path base32-encoded.
#[derive(Debug, PartialEq)]
struct Decorated<'a> {
    name: &'a str,
    owner: Option<String>,
    overrides: Option<String>,
}

impl<'a> Decorated<'a> {
    fn parse(ident: &'a str) -> Option<Self> {
        let first = [DECORATION_PRE, OVERRIDE_PRE]
            .iter()
            .filter_map(|m| ident.find(m))
            .min()?;
        let mut d = Decorated {
            name: &ident[..first],
            owner: None,
            overrides: None,
        };
        if d.name.is_empty() {
            return None;
        }
        let mut rest = &ident[first..];
        while !rest.is_empty() {
            let (marker, slot) = if let Some(r) = rest.strip_prefix(DECORATION_PRE) {
                (r, &mut d.owner)
            } else if let Some(r) = rest.strip_prefix(OVERRIDE_PRE) {
                (r, &mut d.overrides)
            } else {
                return None;
            };
            // The payload runs to the next marker; its closing `X` is itself a base32 letter.
            let end = [DECORATION_PRE, OVERRIDE_PRE]
                .iter()
                .filter_map(|m| marker.find(m))
                .min()
                .unwrap_or(marker.len());
            let module = marker[..end].strip_suffix('X').and_then(base32_decode)?;
            if slot.replace(module).is_some() {
                return None;
            }
            rest = &marker[end..];
        }
        Some(d)
    }

    /// The module-prefixed name: `candela_phong_shade`, or for an override
    /// `[owner_]candela_phong_shade_override`.
    fn qualified(&self) -> String {
        let prefix = |path: &str| path.replace("::", "_") + "_";
        let mut name = self.owner.as_deref().map(prefix).unwrap_or_default();
        if let Some(target) = &self.overrides {
            name.push_str(&prefix(target));
        }
        name.push_str(self.name);
        if self.overrides.is_some() {
            name.push_str("_override");
        }
        // Quoted naga_oil module paths may hold characters no identifier can.
        name.chars()
            .map(|c| {
                if c.is_alphanumeric() || c == '_' {
                    c
                } else {
                    '_'
                }
            })
            .collect::<String>()
            .replace("__", "_")
    }
}

/// Words a declaration must not take: WGSL's keywords and reserved words, and the predeclared
/// types, enumerants and built-in functions, which a declaration would shadow.
fn reserved(name: &str) -> bool {
    name == "_"
        || name.starts_with("__")
        || naga::keywords::wgsl::RESERVED.contains(&name)
        || naga::keywords::wgsl::BUILTIN_IDENTIFIERS.contains(&name)
}

/// An identifier in WGSL text; `member` marks a struct member's declaration or a `.` access,
/// which name members and swizzles rather than module-scope or local items.
struct Ident {
    start: usize,
    end: usize,
    member: bool,
}

/// The identifiers of WGSL text as naga writes it (no comments, no strings).
fn identifiers(text: &str) -> Vec<Ident> {
    let bytes = text.as_bytes();
    let is_ident = |b: u8| b.is_ascii_alphanumeric() || b == b'_' || b >= 0x80;
    let mut out: Vec<Ident> = Vec::new();
    let mut last = 0u8; // the last byte that is not whitespace
    let mut after_struct = false; // `struct Name` read, its `{` not yet
    let mut in_struct = false;
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        if b.is_ascii_whitespace() {
            i += 1;
            continue;
        }
        if b.is_ascii_digit() {
            // A number with its suffix (`23u`, `0.5f`, `0x1p4`): no identifier inside.
            while i < bytes.len() && (is_ident(bytes[i]) || bytes[i] == b'.') {
                i += 1;
            }
            last = b'0';
            continue;
        }
        if is_ident(b) {
            let start = i;
            while i < bytes.len() && is_ident(bytes[i]) {
                i += 1;
            }
            let next = bytes[i..].iter().find(|c| !c.is_ascii_whitespace());
            let member = last == b'.' || (in_struct && next == Some(&b':'));
            if &text[start..i] == "struct" && !member {
                after_struct = true;
            }
            out.push(Ident {
                start,
                end: i,
                member,
            });
            last = b'a';
            continue;
        }
        match b {
            b'{' if after_struct => {
                after_struct = false;
                in_struct = true;
            }
            b'}' => in_struct = false,
            _ => {}
        }
        last = b;
        i += 1;
    }
    out
}

/// RFC 4648 base32 without padding, as naga_oil encodes module paths.
fn base32_decode(text: &str) -> Option<String> {
    let mut bits = 0u32;
    let mut count = 0;
    let mut bytes = Vec::new();
    for c in text.bytes() {
        let value = match c {
            b'A'..=b'Z' => c - b'A',
            b'2'..=b'7' => c - b'2' + 26,
            _ => return None,
        };
        bits = (bits << 5) | u32::from(value);
        count += 5;
        if count >= 8 {
            count -= 8;
            bytes.push((bits >> count) as u8);
            bits &= (1 << count) - 1;
        }
    }
    String::from_utf8(bytes).ok().filter(|s| !s.is_empty())
}

/// Removes what no entry point uses (functions, globals, types, constants that are not named),
/// then validates again: a pipeline's WGSL then shows exactly what it runs.
pub fn compact(file_path: &str, composed: Composed) -> Result<Composed, Error> {
    let mut module = composed.module;
    naga::compact::compact(&mut module, naga::compact::KeepUnused::No);
    validate(file_path, module)
}

pub(crate) fn error_chain(e: &dyn std::error::Error) -> String {
    let mut message = e.to_string();
    let mut source = e.source();
    while let Some(cause) = source {
        message.push_str(": ");
        message.push_str(&cause.to_string());
        source = cause.source();
    }
    message
}

/// `source`'s lines with comments blanked, and each `#import` statement in them as the range
/// of its lines: like naga_oil, a statement runs on over further lines while a brace is open.
fn import_statements(source: &str) -> (Vec<String>, Vec<(usize, usize)>) {
    let mut lines = source.lines();
    let lines: Vec<String> = lines.replace_comments().map(|l| l.into_owned()).collect();
    let mut statements = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        if !is_import(&lines[i]) {
            i += 1;
            continue;
        }
        let first = i;
        let mut open = 0usize;
        while i < lines.len() {
            open += lines[i].matches('{').count();
            open = open.saturating_sub(lines[i].matches('}').count());
            i += 1;
            if open == 0 {
                break;
            }
        }
        statements.push((first, i));
    }
    (lines, statements)
}

/// Which of `lines` (`source`'s, with `statements` its imports, from [`import_statements`])
/// `defs` compose, as naga_oil's preprocessor decides: a marker stands in for each import
/// statement, and the preprocessor keeps an active line and blanks the others. The defs are those
/// given and the shader's own `#define`s, as naga_oil composes with them. `None` where the
/// preprocessor refuses the source (an `#if` on a def not given, say).
fn active_lines(
    source: &str,
    lines: &[String],
    statements: &[(usize, usize)],
    defs: &HashMap<String, ShaderDefValue>,
) -> Option<Vec<bool>> {
    let mut marked: Vec<&str> = lines.iter().map(String::as_str).collect();
    for &(first, end) in statements {
        marked[first] = IMPORT_MARKER;
        for line in &mut marked[first + 1..end] {
            *line = "";
        }
    }
    let mut all_defs = defs.clone();
    all_defs.extend(get_preprocessor_data(source).2);
    let output = PREPROCESSOR
        .preprocess(&marked.join("\n"), &all_defs)
        .ok()?;
    let mut active: Vec<bool> = output
        .preprocessed_source
        .lines()
        .map(|l| !l.trim().is_empty())
        .collect();
    active.resize(lines.len(), false);
    Some(active)
}

/// The names of a module's functions, named types, constants, overrides and module-scope
/// variables.
fn module_items(module: &naga::Module) -> impl Iterator<Item = &str> {
    module
        .functions
        .iter()
        .map(|(_, f)| &f.name)
        .chain(module.types.iter().map(|(_, t)| &t.name))
        .chain(module.constants.iter().map(|(_, c)| &c.name))
        .chain(module.overrides.iter().map(|(_, o)| &o.name))
        .chain(module.global_variables.iter().map(|(_, v)| &v.name))
        .flatten()
        .map(String::as_str)
}

/// The names of a module's own items, sorted: those naga_oil did not decorate with another
/// module's path.
fn own_items(module: &naga::Module) -> Vec<String> {
    let mut items: Vec<String> = module_items(module)
        .filter(|name| Decorated::parse(name).is_none() && !name.contains(DECORATION_PRE))
        .map(str::to_string)
        .collect();
    items.sort();
    items.dedup();
    items
}

/// Refuses a composed module in which one of candela's uniforms is larger than WebGPU's default
/// binding ([`Error::UniformTooLarge`]). `path_of` takes a global's name apart into its module
/// and item (`candela::lights`, `lights`) as the composer named it; the size is naga's layout of
/// the composed type, and the counts are the lengths of its arrays.
pub(crate) fn check_uniform_sizes(
    file_path: &str,
    module: &naga::Module,
    path_of: &dyn Fn(&str) -> Option<(String, String)>,
) -> Result<(), Error> {
    use crate::layout::MAX_UNIFORM_BINDING_SIZE;

    let uniforms: Vec<_> = module
        .global_variables
        .iter()
        .filter(|(_, v)| v.space == naga::AddressSpace::Uniform)
        .filter_map(|(_, v)| Some((path_of(v.name.as_deref()?)?, v.ty)))
        .collect();
    if uniforms.is_empty() {
        return Ok(());
    }
    let mut layouter = naga::proc::Layouter::default();
    layouter
        .update(module.to_ctx())
        .map_err(|e| Error::Validation {
            file: file_path.to_string(),
            message: format!("cannot lay out its types: {e}"),
        })?;
    for ((owner, name), ty) in uniforms {
        // Each of candela's uniforms: the defs that size its arrays, by member, and the remedy.
        let (sized_by, remedy): (&[(&str, &str)], _) = match (owner.as_str(), name.as_str()) {
            ("candela::lights", "lights") => (
                &[
                    ("directional", defs::DIRECTIONAL_LIGHTS),
                    ("point", defs::POINT_LIGHTS),
                    ("spot", defs::SPOT_LIGHTS),
                ],
                "specialise fewer lights, or use the storage light list `candela::light_list`, \
                 which takes any number of lights",
            ),
            ("candela::light_list", "light_list") => (
                &[("lights", defs::LIGHT_LIST_CAPACITY)],
                "give a smaller capacity, or leave out CANDELA_LIGHT_LIST_UNIFORM: the storage \
                 light list takes any number of lights",
            ),
            _ => continue,
        };
        let size = u64::from(layouter[ty].size);
        if size <= MAX_UNIFORM_BINDING_SIZE {
            continue;
        }
        let counts: Vec<String> = match &module.types[ty].inner {
            naga::TypeInner::Struct { members, .. } => members
                .iter()
                .filter_map(|m| {
                    let def = sized_by
                        .iter()
                        .find(|(member, _)| m.name.as_deref() == Some(member))?
                        .1;
                    match module.types[m.ty].inner {
                        naga::TypeInner::Array {
                            size: naga::ArraySize::Constant(n),
                            ..
                        } => Some(format!("{def} = {n}")),
                        _ => None,
                    }
                })
                .collect(),
            _ => Vec::new(),
        };
        return Err(Error::UniformTooLarge {
            file: file_path.to_string(),
            uniform: format!("{owner}::{name}"),
            counts: counts.join(", "),
            size,
            limit: MAX_UNIFORM_BINDING_SIZE,
            remedy,
        });
    }
    Ok(())
}

/// Whether a (comment-free) line starts an `#import`, as naga_oil recognises one.
fn is_import(line: &str) -> bool {
    line.trim_start()
        .strip_prefix('#')
        .map(str::trim_start)
        .and_then(|rest| rest.strip_prefix("import"))
        .is_some_and(|rest| rest.starts_with(char::is_whitespace))
}

/// Parses a def given as `NAME`, `NAME=true|false`, `NAME=<i32>` or `NAME=<u32>u`
/// (`NAME` alone means `NAME=true`).
///
/// ```
/// use naga_oil::compose::ShaderDefValue;
/// assert_eq!(candela::parse_def("LIGHTS=4")?, ("LIGHTS".to_string(), ShaderDefValue::Int(4)));
/// assert_eq!(candela::parse_def("GOURAUD")?, ("GOURAUD".to_string(), ShaderDefValue::Bool(true)));
/// assert!(candela::parse_def("=3").is_err());
/// # Ok::<(), candela::Error>(())
/// ```
pub fn parse_def(text: &str) -> Result<(String, ShaderDefValue), Error> {
    let invalid = || Error::InvalidShaderDef(text.to_string());
    let (name, value) = match text.split_once('=') {
        Some((name, value)) => (name.trim(), Some(value.trim())),
        None => (text.trim(), None),
    };
    let valid_name = name
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !valid_name {
        return Err(invalid());
    }
    let value = match value {
        None | Some("true") => ShaderDefValue::Bool(true),
        Some("false") => ShaderDefValue::Bool(false),
        Some(v) => match v.strip_suffix('u') {
            Some(u) => ShaderDefValue::UInt(u.parse().map_err(|_| invalid())?),
            None => ShaderDefValue::Int(v.parse().map_err(|_| invalid())?),
        },
    };
    Ok((name.to_string(), value))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decorated(module: &str, name: &str) -> String {
        Composer::decorated_name(Some(module), name)
    }

    #[test]
    fn decorated_names_read_as_plain_names_where_unambiguous() {
        let shade = decorated("candela::phong", "shade");
        let text = format!("fn {shade}() -> f32 {{ return 1.0; }}\nlet c = {shade}();");
        assert_eq!(
            undecorate(&text),
            "fn shade() -> f32 { return 1.0; }\nlet c = shade();"
        );
        assert_eq!(undecorate("no decorations"), "no decorations");
        assert_eq!(item_path(&shade), "candela::phong::shade");
        assert_eq!(item_path("fs_main"), "fs_main");
    }

    #[test]
    fn clashing_names_take_their_module_path() {
        let a = decorated("candela::specular", "phong");
        let b = decorated("my::lights", "phong");
        let text = format!("{a}(); {b}();");
        assert_eq!(
            undecorate(&text),
            "candela_specular_phong(); my_lights_phong();"
        );
        // An undecorated `shade` (here a local) or a built-in's name keeps the plain name out.
        let shade = decorated("candela::phong", "shade");
        let reflect = decorated("candela::color", "reflect");
        let text = format!("let shade = {shade}(); let r = {reflect}(); let s = shade.x;");
        assert_eq!(
            undecorate(&text),
            "let shade = candela_phong_shade(); let r = candela_color_reflect(); let s = shade.x;"
        );
        // Even the module path can be taken: a suffix makes it unique.
        let text = format!("let candela_phong_shade = 1; let shade = {shade}();");
        assert_eq!(
            undecorate(&text),
            "let candela_phong_shade = 1; let shade = candela_phong_shade_2();"
        );
    }

    #[test]
    fn members_and_swizzles_do_not_clash_with_module_items() {
        let specular = decorated("candela::specular", "specular");
        let text = format!("struct L {{\n    specular: f32,\n}}\nlet s = {specular}(l.specular);");
        assert_eq!(
            undecorate(&text),
            "struct L {\n    specular: f32,\n}\nlet s = specular(l.specular);"
        );
    }

    #[test]
    fn overrides_decode_both_parts() {
        let target = Composer::decorated_name(Some("candela::phong"), "");
        let encoded = target
            .strip_prefix(DECORATION_PRE)
            .and_then(|t| t.strip_suffix('X'))
            .unwrap();
        let top = format!("shade{OVERRIDE_PRE}{encoded}X");
        let owned = format!(
            "{top}{}",
            Composer::decorated_name(Some("my::lights"), "").as_str()
        );
        let parsed = Decorated::parse(&owned).unwrap();
        assert_eq!(parsed.name, "shade");
        assert_eq!(parsed.owner.as_deref(), Some("my::lights"));
        assert_eq!(parsed.overrides.as_deref(), Some("candela::phong"));
        assert_eq!(item_path(&owned), "my::lights::candela::phong::shade");
        let virtual_fn = decorated("candela::phong", "shade");
        assert_eq!(
            undecorate(&format!("{virtual_fn} {top} {owned}")),
            "candela_phong_shade candela_phong_shade_override my_lights_candela_phong_shade_override"
        );
        assert_eq!(undecorate(&top), "shade");
        // A marker whose payload is not base32 is left alone.
        let broken = format!("x{DECORATION_PRE}not_base32X");
        assert_eq!(undecorate(&broken), broken);
    }

    #[test]
    fn import_lines_are_recognised_as_naga_oil_does() {
        assert!(is_import("#import a::b"));
        assert!(is_import("  #  import a::{b,\n"));
        assert!(!is_import("#important"));
        assert!(!is_import("#define_import_path a"));
    }

    #[test]
    fn defs_are_collected_from_conditionals_only() {
        let mut defs = BTreeSet::new();
        modules::collect_defs(
            "#ifdef A_1\n  #ifndef B\n#if C == 3\n#else ifdef D\n#define_import_path x::y\n#import q\n",
            &mut defs,
        );
        let found: Vec<_> = defs.into_iter().collect();
        assert_eq!(found, ["A_1", "B", "C", "D"]);
    }
}
