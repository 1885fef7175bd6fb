//! What colour a pixel must have: a CPU rasterisation of the scene in f64 that finds the
//! triangle covering a pixel centre, interpolates its attributes perspective-correctly as the GPU
//! does, and shades the fragment with the f64 twin (of the lecture's light, or of the scene's
//! light sources in the form the object's shader reads them): the pixel's value, which every
//! 8-bit target the renderer draws into holds, sRGB or not (the lecture's colour as it is, the
//! physically based radiance tone-mapped and sRGB-encoded).

use glam::{DMat3, DVec2, DVec3, DVec4, Mat4};

use super::lecture::{Lighting, Object, Scene};
use super::mesh;
use candela::layout::Model;
use candela::reference;
use candela::variant::{LightLayout, NormalTransform, Pipeline, Shading, Variant};

/// How far from every triangle a background pixel's distance is measured, in pixels.
const NEAR: f64 = 4.0;

/// The expected colour at a pixel, and how safe the pixel is to probe.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Expected {
    /// The index of the object seen there, or `None` for the background.
    pub object: Option<usize>,
    /// The twin's value of the pixel, before it is clamped to [0, 1]: the lecture's colour as
    /// its model computes it (display-referred, as OpenGL's default framebuffer shows it), the
    /// physically based radiance through Khronos PBR Neutral and the sRGB curve.
    pub value: DVec3,
    /// The pixel's bytes, `round(255 clamp(value, 0, 1))`, in any 8-bit target.
    pub bytes: [u8; 3],
    /// Distance in pixels from the pixel centre to the nearest edge of the covering triangle or
    /// of another object's triangle (an occluder's silhouette), or for the background to the
    /// nearest triangle (infinite beyond a few pixels): probes away from edges are not at the
    /// mercy of the rasteriser's tie rules.
    pub edge_distance: f64,
    /// The world-space position of the fragment.
    pub position: DVec3,
}

/// A pixel value's bytes in an 8-bit target.
pub fn to_bytes(c: DVec3) -> [u8; 3] {
    [c.x, c.y, c.z].map(|x| (x.clamp(0.0, 1.0) * 255.0).round() as u8)
}

/// The normal the vertex stage passes on, before interpolation: the variant's `world_normal`
/// with the normal matrix the renderer uploads.
fn world_normal(normals: NormalTransform, model: Mat4, n: DVec3) -> DVec3 {
    let cpu = Model::new(model).normal_matrix.as_dmat3();
    reference::world_normal(normals, DMat3::from_mat4(model.as_dmat4()), cpu, n)
}

struct Triangle {
    object: usize,
    screen: [DVec2; 3],
    w: [f64; 3],
    depth: [f64; 3],
    world: [DVec3; 3],
    normal: [DVec3; 3],
    min: DVec2,
    max: DVec2,
}

/// A scene rasterised on the CPU once, to ask the colour of any pixel of a `width x height` image.
pub struct Probe<'a> {
    scene: &'a Scene,
    width: u32,
    height: u32,
    eye: DVec3,
    /// The scene's light sources as the twin takes them, specialised and as a list.
    sources: Option<(reference::DLights, reference::DLightList)>,
    triangles: Vec<Triangle>,
    /// For each [`TILE`]-pixel square, row by row, the triangles within [`NEAR`] of it.
    tiles: Vec<Vec<usize>>,
    columns: usize,
}

/// The side of the squares the probe sorts triangles into, in pixels.
const TILE: f64 = 16.0;

impl<'a> Probe<'a> {
    /// Transforms every triangle of `scene` to the pixels of a `width x height` image.
    pub fn new(scene: &'a Scene, width: u32, height: u32) -> Self {
        let aspect = width as f32 / height.max(1) as f32;
        let camera = scene.camera.uniform(aspect);
        let view_proj = camera.view_proj.as_dmat4();
        let to_pixels = |clip: DVec4| {
            DVec2::new(
                (clip.x / clip.w + 1.0) * 0.5 * f64::from(width),
                (1.0 - clip.y / clip.w) * 0.5 * f64::from(height),
            )
        };
        let phase = f64::from(scene.phase);
        let mut triangles = Vec::new();
        for (index, object) in scene.objects.iter().enumerate() {
            let built = object.mesh.build();
            let model = object.model.as_dmat4();
            let normals = object.drawn_variant().normals;
            let vertex = |i: u32| {
                let (p, n) = mesh::vertex(&built, i, |g| {
                    let g = g.as_dvec2();
                    (
                        reference::ripple(g, phase).as_vec3(),
                        reference::ripple_normal_unnormalized(g, phase).as_vec3(),
                    )
                });
                let world = model.transform_point3(p.as_dvec3());
                (
                    world,
                    world_normal(normals, object.model, n.as_dvec3()),
                    view_proj * world.extend(1.0),
                )
            };
            for tri in built.triangles() {
                let v = tri.map(vertex);
                // Nothing behind the camera is probed (no clipping here).
                if v.iter().any(|(_, _, clip)| clip.w <= 1e-6) {
                    continue;
                }
                let screen = v.map(|(_, _, clip)| to_pixels(clip));
                triangles.push(Triangle {
                    object: index,
                    screen,
                    w: v.map(|(_, _, c)| c.w),
                    depth: v.map(|(_, _, c)| c.z / c.w),
                    world: v.map(|(p, _, _)| p),
                    normal: v.map(|(_, n, _)| n),
                    min: screen[0].min(screen[1]).min(screen[2]),
                    max: screen[0].max(screen[1]).max(screen[2]),
                });
            }
        }
        let eye = camera.position.as_dvec3();
        let columns = (f64::from(width) / TILE).ceil().max(1.0) as usize;
        let rows = (f64::from(height) / TILE).ceil().max(1.0) as usize;
        let mut tiles = vec![Vec::new(); columns * rows];
        let tile = |v: f64, count: usize| ((v / TILE).floor().max(0.0) as usize).min(count - 1);
        for (index, t) in triangles.iter().enumerate() {
            let (min, max) = (t.min - DVec2::splat(NEAR), t.max + DVec2::splat(NEAR));
            if max.x < 0.0 || max.y < 0.0 || min.x > f64::from(width) || min.y > f64::from(height) {
                continue;
            }
            for row in tile(min.y, rows)..=tile(max.y, rows) {
                for column in tile(min.x, columns)..=tile(max.x, columns) {
                    tiles[row * columns + column].push(index);
                }
            }
        }
        let sources = scene
            .sources
            .as_ref()
            .map(|s| ((&s.specialised()).into(), (&s.list()).into()));
        Self {
            scene,
            width,
            height,
            eye,
            sources,
            triangles,
            tiles,
            columns,
        }
    }

    /// The colour the scene must have at pixel (x, y).
    pub fn expected(&self, x: u32, y: u32) -> Expected {
        let pixel = DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
        let edge = |a: DVec2, b: DVec2, p: DVec2| (b - a).perp_dot(p - a);
        let mut best: Option<(f64, &Triangle, [f64; 3])> = None;
        for t in self.near(pixel) {
            if pixel.cmplt(t.min).any() || pixel.cmpgt(t.max).any() {
                continue;
            }
            let s = t.screen;
            let area = edge(s[0], s[1], s[2]);
            if area.abs() < 1e-12 {
                continue;
            }
            let lambda = [
                edge(s[1], s[2], pixel) / area,
                edge(s[2], s[0], pixel) / area,
                edge(s[0], s[1], pixel) / area,
            ];
            if lambda.iter().any(|&l| l < 0.0) {
                continue;
            }
            let depth: f64 = (0..3).map(|i| lambda[i] * t.depth[i]).sum();
            if !(0.0..=1.0).contains(&depth) || best.as_ref().is_some_and(|(d, _, _)| *d <= depth) {
                continue;
            }
            best = Some((depth, t, lambda));
        }
        let Some((_, t, lambda)) = best else {
            let [r, g, b, _] = self.scene.clear;
            let value = DVec3::new(r, g, b);
            return Expected {
                object: None,
                value,
                bytes: to_bytes(value),
                edge_distance: self.nearest_triangle(pixel, None),
                position: DVec3::ZERO,
            };
        };
        let s = t.screen;
        let edge_distance = [(s[1], s[2]), (s[2], s[0]), (s[0], s[1])]
            .map(|(a, b)| edge(a, b, pixel).abs() / (b - a).length())
            .into_iter()
            .fold(f64::INFINITY, f64::min)
            .min(self.nearest_triangle(pixel, Some(t.object)));
        // Perspective-correct weights, as the GPU interpolates vertex outputs.
        let weights = [0, 1, 2].map(|i| lambda[i] / t.w[i]);
        let total: f64 = weights.iter().sum();
        let mu = weights.map(|w| w / total);
        let interpolate = |f: &dyn Fn(usize) -> DVec3| (0..3).map(|i| mu[i] * f(i)).sum::<DVec3>();
        let position = interpolate(&|i| t.world[i]);
        let object = &self.scene.objects[t.object];
        let value = if object.pipeline == Pipeline::Lamp {
            DVec3::ONE
        } else {
            let variant = object.drawn_variant();
            let shade = |p: DVec3, n: DVec3| self.shade(object, &variant, p, n);
            if variant.shading == Shading::PerVertex {
                interpolate(&|i| shade(t.world[i], t.normal[i]))
            } else {
                shade(position, interpolate(&|i| t.normal[i]))
            }
        };
        Expected {
            object: Some(t.object),
            value,
            bytes: to_bytes(value),
            edge_distance,
            position,
        }
    }

    /// The twin's colour of `object` at `position` with `normal`, lit as its shader lights it.
    fn shade(&self, object: &Object, variant: &Variant, position: DVec3, normal: DVec3) -> DVec3 {
        let material = object.material.into();
        if let (Some(pbr), Lighting::Sources, Some((lights, list))) =
            (object.pbr, object.lighting, &self.sources)
        {
            // The light pipeline's physically based radiance, through its tone map, encoded.
            let pbr = pbr.into();
            let terms = variant.pbr_terms();
            let radiance = match variant.lights {
                LightLayout::Specialised(_) => {
                    reference::pbr_shade_lights_with(terms, pbr, normal, position, self.eye, lights)
                }
                _ => reference::pbr_shade_light_range_with(
                    terms,
                    pbr,
                    normal,
                    position,
                    self.eye,
                    0,
                    u32::MAX,
                    list,
                ),
            };
            return reference::linear_to_srgb(reference::tonemap_pbr_neutral(radiance));
        }
        match (object.lighting, &self.sources) {
            (Lighting::Lecture, _) => reference::shade_with(
                variant.terms(),
                material,
                self.scene.light.into(),
                normal,
                position,
                self.eye,
            ),
            (Lighting::Sources, Some((lights, list))) => match variant.lights {
                LightLayout::Specialised(_) => reference::shade_lights_with(
                    variant.terms(),
                    material,
                    normal,
                    position,
                    self.eye,
                    lights,
                ),
                // The dynamic list, and any layout to come: every light in the scene.
                _ => reference::shade_light_range_with(
                    variant.terms(),
                    material,
                    normal,
                    position,
                    self.eye,
                    0,
                    u32::MAX,
                    list,
                ),
            },
            // The renderer refuses to draw such an object: nothing lights it.
            (Lighting::Sources, None) => DVec3::ZERO,
        }
    }

    /// The triangles within [`NEAR`] pixels of `pixel`'s tile.
    fn near(&self, pixel: DVec2) -> impl Iterator<Item = &Triangle> {
        let column = ((pixel.x / TILE) as usize).min(self.columns - 1);
        let row = ((pixel.y / TILE) as usize).min(self.tiles.len() / self.columns - 1);
        self.tiles[row * self.columns + column]
            .iter()
            .map(|&i| &self.triangles[i])
    }

    /// Distance from `pixel` to the nearest triangle, up to [`NEAR`] pixels (infinite beyond),
    /// leaving out those of object `except`: a background pixel beside a silhouette, or an
    /// object's pixel beside another object's, is as much at the rasteriser's mercy as one
    /// beside an edge inside.
    fn nearest_triangle(&self, pixel: DVec2, except: Option<usize>) -> f64 {
        let segment = |a: DVec2, b: DVec2| {
            let ab = b - a;
            let t = ((pixel - a).dot(ab) / ab.length_squared().max(1e-300)).clamp(0.0, 1.0);
            (a + t * ab).distance(pixel)
        };
        let near = DVec2::splat(NEAR);
        self.near(pixel)
            .filter(|t| Some(t.object) != except)
            .filter(|t| !(pixel.cmplt(t.min - near).any() || pixel.cmpgt(t.max + near).any()))
            .flat_map(|t| {
                let s = t.screen;
                [
                    segment(s[0], s[1]),
                    segment(s[1], s[2]),
                    segment(s[2], s[0]),
                ]
            })
            .filter(|&d| d < NEAR)
            .fold(f64::INFINITY, f64::min)
    }

    /// The image size the probe was made for.
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }
}
