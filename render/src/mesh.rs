//! The lecture's meshes: the cube (36 vertices, position + normal, stride 6 floats), a UV sphere
//! with analytic normals, and the parametric surface's grid with its index buffer.

use glam::{Vec2, Vec3};

/// A vertex of the lit object and the lamp: position @location(0), normal @location(1).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Vertex {
    /// Object-space position.
    pub position: [f32; 3],
    /// Object-space normal.
    pub normal: [f32; 3],
}

/// A triangle mesh: vertices and, for indexed meshes, three indices per triangle.
#[derive(Clone, Debug, PartialEq)]
pub enum Mesh {
    /// Position-and-normal vertices, drawn as triangles (indexed where `indices` is not empty).
    Lit {
        /// The vertices.
        vertices: Vec<Vertex>,
        /// Three per triangle, or empty for a plain triangle list.
        indices: Vec<u32>,
    },
    /// Grid points (x, y) for the surface pipeline, which computes height and normal itself.
    Grid {
        /// The grid points.
        points: Vec<[f32; 2]>,
        /// Three per triangle.
        indices: Vec<u32>,
    },
}

impl Mesh {
    /// Vertex positions and index triples as the GPU assembles them (for the CPU probe). Grid
    /// points are returned with z = 0: the surface pipeline lifts them.
    pub fn triangles(&self) -> Vec<[u32; 3]> {
        let (count, indices) = match self {
            Mesh::Lit { vertices, indices } => (vertices.len(), indices),
            Mesh::Grid { points, indices } => (points.len(), indices),
        };
        if indices.is_empty() {
            (0..count as u32 / 3)
                .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
                .collect()
        } else {
            indices.chunks(3).map(|c| [c[0], c[1], c[2]]).collect()
        }
    }
}

/// The lecture's cube: 36 vertices from `float vertices[]`, each face two triangles with the
/// face's normal, centred on the origin with side 1.
pub fn cube() -> Mesh {
    #[rustfmt::skip]
    const DATA: [f32; 216] = [
        -0.5, -0.5, -0.5,  0.0,  0.0, -1.0,   0.5, -0.5, -0.5,  0.0,  0.0, -1.0,
         0.5,  0.5, -0.5,  0.0,  0.0, -1.0,   0.5,  0.5, -0.5,  0.0,  0.0, -1.0,
        -0.5,  0.5, -0.5,  0.0,  0.0, -1.0,  -0.5, -0.5, -0.5,  0.0,  0.0, -1.0,
        -0.5, -0.5,  0.5,  0.0,  0.0,  1.0,   0.5, -0.5,  0.5,  0.0,  0.0,  1.0,
         0.5,  0.5,  0.5,  0.0,  0.0,  1.0,   0.5,  0.5,  0.5,  0.0,  0.0,  1.0,
        -0.5,  0.5,  0.5,  0.0,  0.0,  1.0,  -0.5, -0.5,  0.5,  0.0,  0.0,  1.0,
        -0.5,  0.5,  0.5, -1.0,  0.0,  0.0,  -0.5,  0.5, -0.5, -1.0,  0.0,  0.0,
        -0.5, -0.5, -0.5, -1.0,  0.0,  0.0,  -0.5, -0.5, -0.5, -1.0,  0.0,  0.0,
        -0.5, -0.5,  0.5, -1.0,  0.0,  0.0,  -0.5,  0.5,  0.5, -1.0,  0.0,  0.0,
         0.5,  0.5,  0.5,  1.0,  0.0,  0.0,   0.5,  0.5, -0.5,  1.0,  0.0,  0.0,
         0.5, -0.5, -0.5,  1.0,  0.0,  0.0,   0.5, -0.5, -0.5,  1.0,  0.0,  0.0,
         0.5, -0.5,  0.5,  1.0,  0.0,  0.0,   0.5,  0.5,  0.5,  1.0,  0.0,  0.0,
        -0.5, -0.5, -0.5,  0.0, -1.0,  0.0,   0.5, -0.5, -0.5,  0.0, -1.0,  0.0,
         0.5, -0.5,  0.5,  0.0, -1.0,  0.0,   0.5, -0.5,  0.5,  0.0, -1.0,  0.0,
        -0.5, -0.5,  0.5,  0.0, -1.0,  0.0,  -0.5, -0.5, -0.5,  0.0, -1.0,  0.0,
        -0.5,  0.5, -0.5,  0.0,  1.0,  0.0,   0.5,  0.5, -0.5,  0.0,  1.0,  0.0,
         0.5,  0.5,  0.5,  0.0,  1.0,  0.0,   0.5,  0.5,  0.5,  0.0,  1.0,  0.0,
        -0.5,  0.5,  0.5,  0.0,  1.0,  0.0,  -0.5,  0.5, -0.5,  0.0,  1.0,  0.0,
    ];
    let vertices = DATA
        .chunks(6)
        .map(|v| Vertex {
            position: [v[0], v[1], v[2]],
            normal: [v[3], v[4], v[5]],
        })
        .collect();
    Mesh::Lit {
        vertices,
        indices: Vec::new(),
    }
}

/// A UV sphere of radius 0.5 with `rings` bands of latitude and `segments` of longitude, its
/// normals the exact unit normals at the vertices.
pub fn sphere(rings: u32, segments: u32) -> Mesh {
    let (rings, segments) = (rings.max(2), segments.max(3));
    let mut vertices = Vec::new();
    for i in 0..=rings {
        let theta = std::f64::consts::PI * f64::from(i) / f64::from(rings);
        for j in 0..=segments {
            let phi = std::f64::consts::TAU * f64::from(j) / f64::from(segments);
            let n = glam::DVec3::new(
                theta.sin() * phi.cos(),
                theta.cos(),
                theta.sin() * phi.sin(),
            );
            vertices.push(Vertex {
                position: (n * 0.5).as_vec3().into(),
                normal: n.as_vec3().into(),
            });
        }
    }
    let row = segments + 1;
    let mut indices = Vec::new();
    for i in 0..rings {
        for j in 0..segments {
            let (a, b) = (i * row + j, (i + 1) * row + j);
            indices.extend_from_slice(&[a, b, a + 1, a + 1, b, b + 1]);
        }
    }
    Mesh::Lit { vertices, indices }
}

/// The lecture's grid: `n x n` points over [-5, 5]^2, point (i, j) at index `i n + j`, and two
/// triangles per cell in the lecture's order.
pub fn grid(n: u32) -> Mesh {
    let n = n.max(2);
    let mut points = Vec::with_capacity((n * n) as usize);
    for i in 0..n {
        for j in 0..n {
            let x = 10.0 * (f64::from(i) / f64::from(n - 1) - 0.5);
            let y = 10.0 * (f64::from(j) / f64::from(n - 1) - 0.5);
            points.push([x as f32, y as f32]);
        }
    }
    let mut indices = Vec::with_capacity((6 * (n - 1) * (n - 1)) as usize);
    for i in 0..n - 1 {
        for j in 0..n - 1 {
            indices.extend_from_slice(&[
                i * n + j,
                i * n + j + 1,
                (i + 1) * n + j + 1,
                i * n + j,
                (i + 1) * n + j,
                (i + 1) * n + j + 1,
            ]);
        }
    }
    Mesh::Grid { points, indices }
}

/// The object-space position and normal of vertex `index` of `mesh`, for the surface lifted by
/// `lift` (the ripple and its normal at a grid point).
pub fn vertex(mesh: &Mesh, index: u32, lift: impl Fn(Vec2) -> (Vec3, Vec3)) -> (Vec3, Vec3) {
    match mesh {
        Mesh::Lit { vertices, .. } => {
            let v = vertices[index as usize];
            (Vec3::from(v.position), Vec3::from(v.normal))
        }
        Mesh::Grid { points, .. } => lift(Vec2::from(points[index as usize])),
    }
}
