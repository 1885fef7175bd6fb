//! The lecture's scenes for the web page (`web/`): everything the page's JavaScript needs to draw
//! them as [`crate::render`] does, made from the same scene functions, written by `candela
//! generate` into `web/scenes.js` and kept from going stale by `candela generate --check`.
//!
//! For each scene: the camera's orbit, the clear colour, and per setting (a basic-lighting term
//! switched off, Gouraud or Phong waves) the objects with their composed WGSL (the plain target's
//! shaders: the page draws into an `rgba8unorm` or `bgra8unorm` canvas), their meshes and the
//! bytes of their uniforms. The camera and the wave's phase change every frame, so the page
//! packs those itself, at the offsets naga's layouter gives (listed under `layouts`).

use std::collections::BTreeMap;

use candela::Error;
use candela::defs::Shading;
use candela::layout::Model;
use candela::pipelines::PipelineShaders;
use candela::variant::Pipeline;
use serde_json::{Value, json};

use crate::camera::FRAMED_ASPECT;
use crate::lecture::{self, BasicLighting, MeshKind, Scene};
use crate::mesh::Mesh;

/// The waves' grid on the page, as the waves viewer draws it.
pub const WAVES_GRID: u32 = 100;

/// The file's text: an ES module exporting `scenes` (by key: `basic_lighting`, `waves`),
/// `shaders` (composed WGSL by variant name), `meshes` and `layouts`.
pub fn scenes_js() -> Result<String, Error> {
    let mut shaders = PipelineShaders::new()?;
    let mut texts: BTreeMap<String, String> = BTreeMap::new();
    let mut meshes: BTreeMap<String, Value> = BTreeMap::new();
    let mut settings = |scene: &Scene| -> Result<Value, Error> {
        let mut objects = Vec::new();
        for object in &scene.objects {
            let variant = object.variant.canonical(object.pipeline);
            let name = object.variant.name(object.pipeline);
            if !texts.contains_key(&name) {
                texts.insert(
                    name.clone(),
                    shaders.get(object.pipeline, variant)?.wgsl.clone(),
                );
            }
            let mesh = mesh_name(object.mesh);
            meshes
                .entry(mesh.clone())
                .or_insert_with(|| mesh_json(&object.mesh.build()));
            objects.push(json!({
                "label": object.label,
                "pipeline": object.pipeline.name(),
                "shader": name,
                "mesh": mesh,
                "material": object.material.to_bytes(),
                "model": Model::new(object.model).to_bytes(),
            }));
        }
        Ok(json!({
            "light": scene.light.to_bytes(),
            "objects": objects,
        }))
    };
    let mut basic = serde_json::Map::new();
    for bits in 0..8u32 {
        let p = BasicLighting {
            ambient: bits & 1 != 0,
            diffuse: bits & 2 != 0,
            specular: bits & 4 != 0,
            ..BasicLighting::default()
        };
        basic.insert(terms_key(&p), settings(&lecture::basic_lighting(&p))?);
    }
    let mut waves = serde_json::Map::new();
    for (key, shading) in [
        ("phong", Shading::PerFragment),
        ("gouraud", Shading::PerVertex),
    ] {
        waves.insert(
            key.into(),
            settings(&lecture::waves(0.0, WAVES_GRID, shading))?,
        );
    }
    let cube = lecture::basic_lighting(&BasicLighting::default());
    let ripple = lecture::waves(0.0, WAVES_GRID, Shading::PerFragment);
    let scenes = json!({
        "basic_lighting": scene_json(
            &cube,
            "Basic Lighting: the coral cube and its lamp",
            Value::Object(basic),
        ),
        "waves": scene_json(
            &ripple,
            "Animated Waves: cos(2r + 2t), normals from the derivatives",
            Value::Object(waves),
        ),
    });
    let layouts = layouts(&mut shaders)?;
    let mut out = String::from(
        "// The lecture's scenes for index.html, made by `cargo run -- generate` from\n\
         // candela-render's scene functions and candela's composed shaders: do not edit.\n",
    );
    for (name, value) in [
        ("scenes", scenes),
        ("shaders", json!(texts)),
        ("meshes", json!(meshes)),
        ("layouts", layouts),
    ] {
        out.push_str(&format!("export const {name} = {value};\n"));
    }
    out.push_str(&format!(
        "export const framedAspect = {};\nexport const basicShininess = {};\n",
        json!(FRAMED_ASPECT),
        json!(BasicLighting::default().shininess)
    ));
    Ok(out)
}

/// The key of a basic-lighting setting: its terms, such as `ambient+diffuse+specular`, or
/// `none`.
pub fn terms_key(p: &BasicLighting) -> String {
    let terms: Vec<&str> = [
        (p.ambient, "ambient"),
        (p.diffuse, "diffuse"),
        (p.specular, "specular"),
    ]
    .iter()
    .filter(|(on, _)| *on)
    .map(|(_, name)| *name)
    .collect();
    if terms.is_empty() {
        "none".into()
    } else {
        terms.join("+")
    }
}

fn scene_json(scene: &Scene, title: &str, settings: Value) -> Value {
    let c = &scene.camera;
    json!({
        "title": title,
        "clear": scene.clear,
        "camera": {
            "target": c.target.to_array(),
            "distance": c.distance,
            "yaw": c.yaw,
            "pitch": c.pitch,
            "fovY": c.fov_y,
        },
        "settings": settings,
    })
}

fn mesh_name(mesh: MeshKind) -> String {
    match mesh {
        MeshKind::Cube => "cube".into(),
        MeshKind::Sphere(r, s) => format!("sphere_{r}x{s}"),
        MeshKind::Grid(n) => format!("grid_{n}"),
    }
}

/// A mesh as the page's vertex and index buffers take it: the floats of each vertex one after
/// another (position and normal, or the grid point), the stride in bytes, the indices.
fn mesh_json(mesh: &Mesh) -> Value {
    match mesh {
        Mesh::Lit { vertices, indices } => {
            let floats: Vec<f32> = vertices
                .iter()
                .flat_map(|v| v.position.into_iter().chain(v.normal))
                .collect();
            json!({ "stride": 24, "vertices": floats, "indices": indices })
        }
        Mesh::Grid { points, indices } => {
            let floats: Vec<f32> = points.iter().flatten().copied().collect();
            json!({ "stride": 8, "vertices": floats, "indices": indices })
        }
    }
}

/// The uniforms the page packs each frame, `Camera` and `Wave`, and `Material` (whose
/// shininess the page's slider sets): each one's size and its members' offsets in bytes, from
/// naga's layouter over the composed surface shader, which declares them all.
fn layouts(shaders: &mut PipelineShaders) -> Result<Value, Error> {
    let composed = shaders.get(Pipeline::Surface, candela::variant::Variant::COMPLETE)?;
    let module = naga::front::wgsl::parse_str(&composed.wgsl)
        .map_err(|e| Error::Input(format!("the composed surface shader: {e}")))?;
    let mut layouter = naga::proc::Layouter::default();
    layouter
        .update(module.to_ctx())
        .map_err(|e| Error::Input(format!("laying out the surface shader: {e}")))?;
    let mut out = serde_json::Map::new();
    for (handle, ty) in module.types.iter() {
        let (Some(name), naga::TypeInner::Struct { members, span }) = (&ty.name, &ty.inner) else {
            continue;
        };
        if !["Camera", "Wave", "Material"].contains(&name.as_str()) {
            continue;
        }
        let offsets: serde_json::Map<String, Value> = members
            .iter()
            .map(|m| (m.name.clone().unwrap_or_default(), json!(m.offset)))
            .collect();
        let size = layouter[handle].size.max(*span);
        out.insert(name.clone(), json!({ "size": size, "members": offsets }));
    }
    if out.len() != 3 {
        return Err(Error::Input(format!(
            "the composed surface shader declares {} of Camera, Wave and Material",
            out.len()
        )));
    }
    Ok(Value::Object(out))
}
