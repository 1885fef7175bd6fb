//! `candela::uber` (`wgsl/uber.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use glam::DVec3;

    use crate::defs::Terms;
    pub use crate::defs::{UBER_AMBIENT, UBER_BLINN_PHONG, UBER_DIFFUSE, UBER_SPECULAR};
    use crate::reference::{DLight, DMaterial, shade_with};

    /// `shade` with each term whose flag is clear set to zero, and Blinn-Phong's lobe under
    /// [`UBER_BLINN_PHONG`]: [`shade_with`] of the terms the flags switch on
    /// ([`Terms::from_uber_flags`]; [`Terms::uber_flags`] is the inverse). Twin of `candela::uber::shade_uber`.
    pub fn shade_uber(
        material: DMaterial,
        light: DLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
        flags: u32,
    ) -> DVec3 {
        let terms = Terms::from_uber_flags(flags);
        shade_with(terms, material, light, normal, frag_pos, view_pos)
    }

    /// The material with the colours of the terms whose flags are clear set to zero: the complete
    /// model then computes exactly what the switched-off shader does.
    pub fn uber_material(material: DMaterial, flags: u32) -> DMaterial {
        Terms::from_uber_flags(flags).apply(material).1
    }
}

pub mod bound {
    use glam::Vec3;

    use crate::accuracy::BVec3;
    use crate::defs::NumericRange;
    use crate::defs::Terms;
    use crate::functions::phong::bound::shade_lobe;
    use crate::reference;
    use crate::{Light, Material};

    /// `shade_uber(..., flags)`: the complete model's bound with the switched-off terms' colours set
    /// to zero (their products are then exactly zero, as the skipped branches are).
    pub fn shade_uber(
        material: &Material,
        light: &Light,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        flags: u32,
        range: NumericRange,
    ) -> BVec3 {
        let material = Material::from(reference::uber_material((*material).into(), flags));
        let lobe = Terms::from_uber_flags(flags)
            .specular
            .unwrap_or(crate::defs::Lobe::Phong);
        shade_lobe(lobe, &material, light, normal, frag_pos, view_pos, range)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::uber`: shade_uber.

    use rand::Rng;

    use glam::Vec3;

    use crate::functions::phong::cases::{scene_edges, scene_sample, shade_args, stress_scenes};
    use crate::verify::cases::three;
    use crate::{Light, Material};

    /// shade_uber's arguments: shade's and the flags.
    type UberArgs = (Material, Light, Vec3, Vec3, Vec3, u32);

    /// shade's arguments (a scene) with `flags`.
    fn with_flags(scene: &crate::functions::phong::cases::Scene, flags: u32) -> UberArgs {
        let (m, l, n, p, v) = shade_args(scene);
        (m, l, n, p, v, flags)
    }
    use crate::verify::{Case, Declaration};
    use crate::{accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![
            Declaration {
                function: "candela::uber::shade_uber",
                domain: "as for shade, flags 0..16",
                rule: "as for shade, with the switched-off terms' colours zero",
                sample: |rng, _| {
                    let scene = scene_sample(rng);
                    with_flags(&scene, rng.random_range(0..16))
                },
                edges: || {
                    scene_edges()
                        .iter()
                        .flat_map(|s| [0u32, 7, 15, 12].map(|f| with_flags(s, f)))
                        .collect()
                },
                stress: stress_uber,
                check: |(m, l, n, p, v, flags), g, range| {
                    let (n64, p64, v64) = (n.as_dvec3(), p.as_dvec3(), v.as_dvec3());
                    three(
                        g,
                        reference::shade_uber(m.into(), l.into(), n64, p64, v64, flags),
                        accuracy::shade_uber(&m, &l, n, p, v, flags, range),
                    )
                },
            }
            .case(),
        ]
    }

    fn stress_uber() -> Vec<UberArgs> {
        stress_scenes()
            .iter()
            .enumerate()
            .map(|(i, s)| with_flags(s, (i % 16) as u32))
            .collect()
    }
}
