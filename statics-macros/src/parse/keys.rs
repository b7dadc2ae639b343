//! The words of the attribute grammar, each list written once: the parsers match against
//! these, and "expected one of ..." messages and did-you-mean suggestions are built from them.

/// The items of a `#[statics(...)]` list, in the order messages list them.
pub const ITEMS: [&str; 19] = [
    "gravity",
    "base",
    "form",
    "frames",
    "link",
    "joint",
    "frame",
    "wrench",
    "constraint",
    "contact",
    "closure",
    "distance",
    "coupling",
    "spring",
    "urdf",
    "urdf_mass",
    "urdf_mimic",
    "mjcf",
    "crate",
];

/// Items written `item(...)`.
pub const LIST_ITEMS: [&str; 10] = [
    "link",
    "joint",
    "frame",
    "wrench",
    "constraint",
    "contact",
    "closure",
    "distance",
    "coupling",
    "spring",
];

/// The structured constraint items (besides `constraint(NAME = e)`).
pub const CONSTRAINT_ITEMS: [&str; 4] = ["contact", "closure", "distance", "coupling"];

/// The items that read a robot from a URDF file.
pub const URDF_ITEMS: [&str; 3] = ["urdf", "urdf_mass", "urdf_mimic"];

/// The item that reads a robot from an MJCF (MuJoCo XML) file.
pub const MJCF_ITEMS: [&str; 1] = ["mjcf"];

/// Settings of `link(NAME, ...)`.
pub const LINK: [&str; 2] = ["mass", "com"];

/// Settings of `joint(NAME, KIND, ...)`.
pub const JOINT: [&str; 8] = [
    "parent", "child", "axis", "xyz", "rpy", "limits", "effort", "velocity",
];

/// The joint kinds of the attribute grammar.
pub const JOINT_KINDS: [&str; 4] = ["revolute", "prismatic", "fixed", "floating"];

/// Settings of `frame(NAME, ...)`.
pub const FRAME: [&str; 3] = ["link", "xyz", "rpy"];

/// Settings of `contact(NAME, ...)`.
pub const CONTACT: [&str; 11] = [
    "frame",
    "plane",
    "offset",
    "sphere",
    "cylinder",
    "through",
    "radius",
    "surface",
    "inside",
    "bilateral",
    "friction",
];

/// The surfaces a contact can be on (one of them per contact).
pub const SURFACES: [&str; 4] = ["plane", "sphere", "cylinder", "surface"];

/// Settings of `closure(NAME, ...)`.
pub const CLOSURE: [&str; 3] = ["frames", "axes", "align"];

/// Settings of `distance(NAME, ...)`.
pub const DISTANCE: [&str; 2] = ["frames", "length"];

/// Settings of `coupling(NAME, ...)`.
pub const COUPLING: [&str; 4] = ["joint", "source", "ratio", "offset"];

/// Settings of `spring(NAME, ...)`.
pub const SPRING: [&str; 6] = [
    "joint",
    "between",
    "stiffness",
    "rest",
    "rest_length",
    "force",
];

/// World axes, as written in `axis = x` and `axes = [x, y]`.
pub const AXES: [&str; 3] = ["x", "y", "z"];

/// The functions of the expression language.
pub const FUNCTIONS: [&str; 4] = ["sin", "cos", "sqrt", "powi"];

/// The constants of `core::f64::consts`, numbers in every expression: bare (`PI`, unless a
/// field or joint has the name) or with their path (`std::f64::consts::PI`,
/// `core::f64::consts::PI`, `f64::consts::PI`, `consts::PI`).
pub const CONSTANTS: [(&str, f64); 19] = {
    use core::f64::consts::*;
    [
        ("PI", PI),
        ("TAU", TAU),
        ("E", E),
        ("FRAC_PI_2", FRAC_PI_2),
        ("FRAC_PI_3", FRAC_PI_3),
        ("FRAC_PI_4", FRAC_PI_4),
        ("FRAC_PI_6", FRAC_PI_6),
        ("FRAC_PI_8", FRAC_PI_8),
        ("FRAC_1_PI", FRAC_1_PI),
        ("FRAC_2_PI", FRAC_2_PI),
        ("FRAC_2_SQRT_PI", FRAC_2_SQRT_PI),
        ("SQRT_2", SQRT_2),
        ("FRAC_1_SQRT_2", FRAC_1_SQRT_2),
        ("LN_2", LN_2),
        ("LN_10", LN_10),
        ("LOG2_E", LOG2_E),
        ("LOG2_10", LOG2_10),
        ("LOG10_E", LOG10_E),
        ("LOG10_2", LOG10_2),
    ]
};

/// The value of the constant `name` of `core::f64::consts`.
pub fn constant(name: &str) -> Option<f64> {
    CONSTANTS.iter().find(|(n, _)| *n == name).map(|&(_, v)| v)
}
