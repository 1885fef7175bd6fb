//! The lecture's 24-material table (from SGI's teapots.c), as constants with names.
//!
//! The table's shininess column is a fraction of 128: teapots.c calls
//! `glMaterialf(GL_FRONT, GL_SHININESS, shine * 128.0)`. candela stores the exponent itself, the
//! table's value times 128: emerald 0.6 -> 76.8, the plastics 0.25 -> 32, the rubbers
//! 0.078125 -> 10. The table's reference look is Blinn-Phong with light ambient 0, diffuse 1,
//! specular 1 and a global ambient of 0.2; the lecture shades it with Phong.

use glam::DVec3;

use crate::{Error, reference};

/// A material of the table with its name.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NamedMaterial {
    /// The name as the table spells it, e.g. `black plastic`.
    pub name: &'static str,
    /// The material in f64, with `shininess` as the exponent (table value times 128).
    pub material: reference::DMaterial,
    /// The table's own shininess column, a fraction of 128.
    pub table_shininess: f64,
}

impl NamedMaterial {
    /// The material as uniform-buffer bytes (each member rounded to f32).
    pub fn gpu(&self) -> crate::Material {
        self.material.into()
    }
}

macro_rules! entry {
    ($ident:ident, $name:literal, $a:expr, $d:expr, $s:expr, $shine:literal) => {
        #[doc = concat!("The table's `", $name, "`; shininess ", stringify!($shine), " x 128.")]
        pub const $ident: NamedMaterial = NamedMaterial {
            name: $name,
            material: reference::DMaterial {
                ambient: DVec3::from_array($a),
                diffuse: DVec3::from_array($d),
                specular: DVec3::from_array($s),
                shininess: $shine * 128.0,
            },
            table_shininess: $shine,
        };
    };
}

entry!(
    EMERALD,
    "emerald",
    [0.0215, 0.1745, 0.0215],
    [0.07568, 0.61424, 0.07568],
    [0.633, 0.727811, 0.633],
    0.6
);
entry!(
    JADE,
    "jade",
    [0.135, 0.2225, 0.1575],
    [0.54, 0.89, 0.63],
    [0.316228, 0.316228, 0.316228],
    0.1
);
entry!(
    OBSIDIAN,
    "obsidian",
    [0.05375, 0.05, 0.06625],
    [0.18275, 0.17, 0.22525],
    [0.332741, 0.328634, 0.346435],
    0.3
);
entry!(
    PEARL,
    "pearl",
    [0.25, 0.20725, 0.20725],
    [1.0, 0.829, 0.829],
    [0.296648, 0.296648, 0.296648],
    0.088
);
entry!(
    RUBY,
    "ruby",
    [0.1745, 0.01175, 0.01175],
    [0.61424, 0.04136, 0.04136],
    [0.727811, 0.626959, 0.626959],
    0.6
);
entry!(
    TURQUOISE,
    "turquoise",
    [0.1, 0.18725, 0.1745],
    [0.396, 0.74151, 0.69102],
    [0.297254, 0.30829, 0.306678],
    0.1
);
entry!(
    BRASS,
    "brass",
    [0.329412, 0.223529, 0.027451],
    [0.780392, 0.568627, 0.113725],
    [0.992157, 0.941176, 0.807843],
    0.21794872
);
entry!(
    BRONZE,
    "bronze",
    [0.2125, 0.1275, 0.054],
    [0.714, 0.4284, 0.18144],
    [0.393548, 0.271906, 0.166721],
    0.2
);
entry!(
    CHROME,
    "chrome",
    [0.25, 0.25, 0.25],
    [0.4, 0.4, 0.4],
    [0.774597, 0.774597, 0.774597],
    0.6
);
entry!(
    COPPER,
    "copper",
    [0.19125, 0.0735, 0.0225],
    [0.7038, 0.27048, 0.0828],
    [0.256777, 0.137622, 0.086014],
    0.1
);
entry!(
    GOLD,
    "gold",
    [0.24725, 0.1995, 0.0745],
    [0.75164, 0.60648, 0.22648],
    [0.628281, 0.555802, 0.366065],
    0.4
);
entry!(
    SILVER,
    "silver",
    [0.19225, 0.19225, 0.19225],
    [0.50754, 0.50754, 0.50754],
    [0.508273, 0.508273, 0.508273],
    0.4
);
entry!(
    BLACK_PLASTIC,
    "black plastic",
    [0.0, 0.0, 0.0],
    [0.01, 0.01, 0.01],
    [0.50, 0.50, 0.50],
    0.25
);
entry!(
    CYAN_PLASTIC,
    "cyan plastic",
    [0.0, 0.1, 0.06],
    [0.0, 0.50980392, 0.50980392],
    [0.50196078, 0.50196078, 0.50196078],
    0.25
);
entry!(
    GREEN_PLASTIC,
    "green plastic",
    [0.0, 0.0, 0.0],
    [0.1, 0.35, 0.1],
    [0.45, 0.55, 0.45],
    0.25
);
entry!(
    RED_PLASTIC,
    "red plastic",
    [0.0, 0.0, 0.0],
    [0.5, 0.0, 0.0],
    [0.7, 0.6, 0.6],
    0.25
);
entry!(
    WHITE_PLASTIC,
    "white plastic",
    [0.0, 0.0, 0.0],
    [0.55, 0.55, 0.55],
    [0.70, 0.70, 0.70],
    0.25
);
entry!(
    YELLOW_PLASTIC,
    "yellow plastic",
    [0.0, 0.0, 0.0],
    [0.5, 0.5, 0.0],
    [0.60, 0.60, 0.50],
    0.25
);
entry!(
    BLACK_RUBBER,
    "black rubber",
    [0.02, 0.02, 0.02],
    [0.01, 0.01, 0.01],
    [0.4, 0.4, 0.4],
    0.078125
);
entry!(
    CYAN_RUBBER,
    "cyan rubber",
    [0.0, 0.05, 0.05],
    [0.4, 0.5, 0.5],
    [0.04, 0.7, 0.7],
    0.078125
);
entry!(
    GREEN_RUBBER,
    "green rubber",
    [0.0, 0.05, 0.0],
    [0.4, 0.5, 0.4],
    [0.04, 0.7, 0.04],
    0.078125
);
entry!(
    RED_RUBBER,
    "red rubber",
    [0.05, 0.0, 0.0],
    [0.5, 0.4, 0.4],
    [0.7, 0.04, 0.04],
    0.078125
);
entry!(
    WHITE_RUBBER,
    "white rubber",
    [0.05, 0.05, 0.05],
    [0.5, 0.5, 0.5],
    [0.7, 0.7, 0.7],
    0.078125
);
entry!(
    YELLOW_RUBBER,
    "yellow rubber",
    [0.05, 0.05, 0.0],
    [0.5, 0.5, 0.4],
    [0.7, 0.7, 0.04],
    0.078125
);
/// All 24 materials, in the order of the lecture's table.
pub const TABLE: [NamedMaterial; 24] = [
    EMERALD,
    JADE,
    OBSIDIAN,
    PEARL,
    RUBY,
    TURQUOISE,
    BRASS,
    BRONZE,
    CHROME,
    COPPER,
    GOLD,
    SILVER,
    BLACK_PLASTIC,
    CYAN_PLASTIC,
    GREEN_PLASTIC,
    RED_PLASTIC,
    WHITE_PLASTIC,
    YELLOW_PLASTIC,
    BLACK_RUBBER,
    CYAN_RUBBER,
    GREEN_RUBBER,
    RED_RUBBER,
    WHITE_RUBBER,
    YELLOW_RUBBER,
];

/// The material called `name`. Case, spaces, `_` and `-` are not significant: `black plastic`,
/// `Black_Plastic` and `black-plastic` are the same. An unknown name is an
/// [`Error::UnknownMaterial`] that lists the table.
///
/// ```
/// let emerald = candela::material_table::by_name("emerald")?;
/// assert_eq!(emerald.material.shininess, 76.8);
/// assert!(candela::material_table::by_name("unobtainium").is_err());
/// # Ok::<(), candela::Error>(())
/// ```
pub fn by_name(name: &str) -> Result<&'static NamedMaterial, Error> {
    let key = normalize(name);
    TABLE
        .iter()
        .find(|m| normalize(m.name) == key)
        .ok_or_else(|| Error::UnknownMaterial {
            name: name.to_string(),
            known: TABLE.iter().map(|m| m.name.to_string()).collect(),
        })
}

fn normalize(name: &str) -> String {
    name.chars()
        .filter(|c| !matches!(c, ' ' | '_' | '-'))
        .flat_map(char::to_lowercase)
        .collect()
}
