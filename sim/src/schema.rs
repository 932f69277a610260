//! What each field of a scenario file and a sweep spec means: its unit, its frame and the values
//! it takes. `kirchhoff default-config` and `kirchhoff sweep --print-spec` print their TOML with
//! these as comments ([`commented`]). The fields are the library types' own (serde); a test
//! checks that every field the default scenarios and the default sweep spec write has an entry
//! here, and that every entry names such a field or one of [`OPTIONAL`].

/// The fields, by their dotted path in a scenario file (a sweep spec's `base.ideal.` and
/// `base.realistic.` tables are scenario files), and what they mean.
pub const FIELDS: &[(&str, &str)] = &[
    (
        "scenario",
        "the scenario: \"bluerov2-helix\", \"cybership2-figure-eight\" or \"bluerov2-realistic\"",
    ),
    (
        "vehicle",
        "the inertia 𝕀 = [[J, D], [Dᵀ, M]] with added mass, body frame (x forward, y starboard, z down)",
    ),
    ("vehicle.j", "rotational inertia J (kg m², 3x3, symmetric)"),
    (
        "vehicle.d",
        "coupling D (kg m, 3x3): π = J ω + D v, p = Dᵀ ω + M v",
    ),
    ("vehicle.m", "mass with added mass M (kg, 3x3, symmetric)"),
    (
        "plant_vehicle",
        "the plant's inertia when it is not the controller's (a study of model error)",
    ),
    ("vessel", "the planar vessel's inertia"),
    (
        "vessel.matrix",
        "𝕀 on SE(2), rows (yaw, surge, sway): kg m², kg m, kg",
    ),
    (
        "gains",
        "the tracker's gains: the potential K_p and the damping K_d",
    ),
    (
        "gains.k_rp",
        "attitude stiffness K^R_p (N m/rad; 3x3 symmetric on SE(3) with λᵢ + λⱼ > 0, a number on SE(2))",
    ),
    (
        "gains.k_rd",
        "attitude damping K^R_d (N m s/rad; 3x3 positive definite on SE(3), a number on SE(2))",
    ),
    (
        "gains.k_xp",
        "position stiffness K^x_p (N/m, positive definite)",
    ),
    (
        "gains.k_xd",
        "position damping K^x_d (N s/m, positive definite)",
    ),
    (
        "helix",
        "the desired trajectory: x_d = (r cos Ωt, r sin Ωt, c t), R_d = R_z(Ωt + ψ₀)",
    ),
    ("helix.radius", "radius r (m)"),
    ("helix.rate", "angular rate Ω (rad/s)"),
    (
        "helix.climb_rate",
        "vertical rate c (m/s, z down: negative climbs); 0 is a level helix, whose bounded lever arm the paper's certificate needs",
    ),
    (
        "helix.heading_offset",
        "heading offset ψ₀ (rad); π/2 points surge along the tangent",
    ),
    (
        "figure_eight",
        "the desired trajectory: x_d = (a sin Ωt, b sin 2Ωt), the heading along the path",
    ),
    ("figure_eight.half_length", "half length a (m)"),
    ("figure_eight.half_width", "half width b (m)"),
    ("figure_eight.rate", "rate Ω (rad/s): a loop takes 2π/Ω"),
    (
        "perturbation",
        "the initial state against the desired one at t = 0",
    ),
    (
        "perturbation.position",
        "position offset (m): x₀ = x_d(0) + offset on SE(3); x₀ = x_d + R_d offset on SE(2)",
    ),
    (
        "perturbation.rotation",
        "rotation vector (rad) applied on the right: R₀ = R_d(0) exp(rotation^×)",
    ),
    (
        "perturbation.heading",
        "heading offset (rad): ψ₀ = ψ_d + heading",
    ),
    (
        "perturbation.momentum",
        "initial body momentum (π, p): kg m²/s, kg m/s; zero is at rest",
    ),
    (
        "integrator",
        "how the closed loop is integrated and recorded",
    ),
    (
        "integrator.method",
        "\"rkmk4\" (fixed step) or \"rkmk45\" (RKMK with the Dormand–Prince 5(4) pair, error-controlled)",
    ),
    (
        "integrator.step",
        "step of rkmk4 (s); on the realistic vehicle the plant's step, dividing the control period",
    ),
    ("integrator.horizon", "simulated time (s)"),
    (
        "integrator.output_every",
        "a CSV row every this many steps (rkmk4) or control samples (realistic)",
    ),
    ("integrator.rtol", "relative tolerance of rkmk45"),
    ("integrator.atol", "absolute tolerance of rkmk45"),
    (
        "integrator.divergence_growth",
        "a run stops as diverged when L_E exceeds this times max(L_E(0), divergence_floor)",
    ),
    (
        "integrator.divergence_floor",
        "the floor of the divergence bound (J)",
    ),
    (
        "model_terms",
        "what the plant has and the controller does not model (zero: the paper's ideal fluid)",
    ),
    (
        "model_terms.linear_damping",
        "linear damping, wrench -D_l U_r (rotation first: N m s/rad, N s/m; SE(2): a 3x3 matrix)",
    ),
    (
        "model_terms.quadratic_damping",
        "quadratic damping, wrench -D_q ⊙ |U_r| ⊙ U_r (rotation first)",
    ),
    (
        "model_terms.current",
        "a constant current in the inertial frame (m/s); it acts only through the damping",
    ),
    (
        "model_terms.disturbance_force",
        "a constant disturbance force in the inertial frame (N)",
    ),
    (
        "model_terms.disturbance_torque",
        "a constant disturbance torque in the inertial frame (N m; SE(2): about the vertical)",
    ),
    (
        "model_terms.restoring",
        "weight and buoyancy (zero by default: the paper's model)",
    ),
    ("model_terms.restoring.weight", "weight W = m g (N)"),
    ("model_terms.restoring.buoyancy", "buoyancy B = ρ g ∇ (N)"),
    (
        "model_terms.restoring.centre_of_gravity",
        "centre of gravity r_g (m, body frame, z down)",
    ),
    (
        "model_terms.restoring.centre_of_buoyancy",
        "centre of buoyancy r_b (m, body frame, z down)",
    ),
    ("controller", "which law flies"),
    (
        "controller.frame",
        "\"spatial\" (the paper's error about the inertial origin) or \"body\" (the body-frame law, independent of the origin)",
    ),
    (
        "controller.restoring",
        "weight and buoyancy: \"ignore\", \"compensate\" (cancel at the measured attitude) or \"credit\" (keep the righting moment as a potential)",
    ),
    (
        "controller.restoring_model",
        "the weight, buoyancy and centres the controller believes (by default the plant's)",
    ),
    (
        "thrusters",
        "the eight thrusters: limits and response the same for all",
    ),
    ("thrusters.max_forward", "largest forward thrust (N)"),
    (
        "thrusters.max_reverse",
        "largest reverse thrust (N, positive)",
    ),
    (
        "thrusters.time_constant",
        "first-order time constant of the response (s); 0 for none",
    ),
    ("thrusters.deadband", "deadband of the command (N)"),
    (
        "thrusters.layout",
        "T1..T8, body frame (x forward, y starboard, z down); they must produce every wrench direction",
    ),
    ("thrusters.layout.position", "where the thruster sits (m)"),
    (
        "thrusters.layout.direction",
        "where its positive thrust pushes (normalised; not zero)",
    ),
    ("allocation", "from the wrench to the thrusts"),
    (
        "allocation.method",
        "\"box-least-squares\" (weighted, within the bounds) or \"pseudo-inverse\" (clipped)",
    ),
    (
        "allocation.torque_weight",
        "weight of the torque error (box least squares)",
    ),
    (
        "allocation.force_weight",
        "weight of the force error (box least squares)",
    ),
    (
        "sampling",
        "how the controller samples, measures and compensates",
    ),
    ("sampling.rate", "control rate (Hz)"),
    ("sampling.delay", "measurement delay (plant steps)"),
    ("sampling.seed", "seed of the measurement noise"),
    (
        "sampling.reanchor",
        "re-anchor the origin at the desired position at every sample (true or false)",
    ),
    (
        "sampling.observer_gain",
        "bandwidth of the disturbance observer (1/s); 0 turns it off",
    ),
    ("sampling.noise", "measurement noise, standard deviations"),
    (
        "sampling.noise.attitude",
        "attitude (rad, per axis, body frame)",
    ),
    ("sampling.noise.position", "position (m, per axis)"),
    (
        "sampling.noise.momentum",
        "momentum (kg m²/s and kg m/s, per component)",
    ),
    // a sweep spec's own fields
    ("samples", "number of samples"),
    ("seed", "seed: each sample is a function of (seed, index)"),
    (
        "max_angle",
        "largest initial attitude error (rad, at most π)",
    ),
    (
        "attitude_distribution",
        "\"uniform-angle\" (the angle uniform in [0, max_angle], the axis uniform) or \"haar\" (uniform on SO(3), restricted to max_angle)",
    ),
    (
        "max_position",
        "initial position errors uniform in a ball of this radius (m)",
    ),
    (
        "max_momentum",
        "initial momentum errors uniform in a ball of this radius",
    ),
    (
        "inertia_error",
        "the plant's J and M diagonals scaled by up to ± this fraction (below 1), unknown to the controller",
    ),
    (
        "max_current",
        "currents uniform in a ball of this radius (m/s), with the base's damping or Wu's",
    ),
    (
        "gain_error",
        "the gains scaled by up to ± this fraction (below 1)",
    ),
    (
        "max_centre_error",
        "the plant's centres of gravity and buoyancy moved within this radius (m), unknown to the controller",
    ),
    (
        "net_buoyancy_error",
        "the plant's buoyancy off by up to ± this (N), unknown to the controller",
    ),
    ("horizon", "each run's horizon (s)"),
    (
        "position_tolerance",
        "converged: the position error below this (m) from some time to the horizon",
    ),
    (
        "attitude_tolerance",
        "… and the attitude error below this (rad)",
    ),
    (
        "realistic",
        "fly bluerov2-realistic instead of the ideal model (true or false)",
    ),
    ("method", "each run's integrator: \"rkmk4\" or \"rkmk45\""),
];

/// Entries for fields that the defaults do not write (they are absent unless given).
pub const OPTIONAL: &[&str] = &["plant_vehicle", "controller.restoring_model"];

/// What `path` means (a sweep spec's `base.ideal.` and `base.realistic.` prefixes are read as
/// the scenario's fields).
pub fn doc(path: &str) -> Option<&'static str> {
    let path = ["base.ideal.", "base.realistic."]
        .iter()
        .find_map(|p| path.strip_prefix(p))
        .unwrap_or(path);
    FIELDS.iter().find(|(p, _)| *p == path).map(|(_, d)| *d)
}

/// The dotted paths of a TOML text's fields and tables, in order, with the line each is on.
pub fn paths(toml: &str) -> Vec<(usize, String)> {
    let mut table = String::new();
    let mut out = Vec::new();
    for (i, line) in toml.lines().enumerate() {
        let t = line.trim();
        if let Some(h) = t.strip_prefix("[[").and_then(|h| h.strip_suffix("]]")) {
            table = h.trim().to_string();
            out.push((i, table.clone()));
        } else if let Some(h) = t.strip_prefix('[').and_then(|h| h.strip_suffix(']')) {
            table = h.trim().to_string();
            out.push((i, table.clone()));
        } else if let Some((k, _)) = t.split_once('=').filter(|_| !t.starts_with('#')) {
            let k = k.trim();
            out.push((
                i,
                if table.is_empty() {
                    k.to_string()
                } else {
                    format!("{table}.{k}")
                },
            ));
        }
    }
    out
}

/// The TOML text with each field's and table's meaning as a comment above it (once per table
/// of an array of tables).
pub fn commented(toml: &str) -> String {
    let documented: std::collections::BTreeMap<usize, String> = paths(toml).into_iter().collect();
    let mut seen = std::collections::BTreeSet::new();
    let mut out = String::new();
    for (i, line) in toml.lines().enumerate() {
        if let Some(path) = documented.get(&i)
            && let Some(d) = doc(path).filter(|_| seen.insert(path.clone()))
        {
            out.push_str("# ");
            out.push_str(d);
            out.push('\n');
        }
        out.push_str(line);
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::AnyScenario;

    /// Every field the default scenarios and the default sweep spec write is documented, and
    /// every entry is such a field (or an optional one): the table cannot drift from the schema.
    #[test]
    fn every_field_has_its_meaning_and_every_meaning_a_field() {
        let texts = [
            AnyScenario::Helix(crate::scenario::Scenario::paper()).to_toml(),
            AnyScenario::Planar(crate::planar::PlanarScenario::cybership2()).to_toml(),
            AnyScenario::Realistic(crate::realistic::RealisticScenario::bluerov2()).to_toml(),
            toml::to_string(&crate::sweep::SweepSpec::default()).unwrap(),
        ];
        let mut written = std::collections::BTreeSet::new();
        for text in &texts {
            for (_, path) in paths(text) {
                assert!(
                    doc(&path).is_some(),
                    "{path} has no entry in schema::FIELDS"
                );
                let bare = ["base.ideal.", "base.realistic."]
                    .iter()
                    .find_map(|p| path.strip_prefix(p))
                    .unwrap_or(&path)
                    .to_string();
                written.insert(bare);
            }
            let c = commented(text);
            assert!(c.lines().filter(|l| l.starts_with("# ")).count() > 10);
            assert_eq!(
                toml::from_str::<toml::Table>(&c).unwrap(),
                toml::from_str::<toml::Table>(text).unwrap()
            );
        }
        for (path, _) in FIELDS {
            assert!(
                written.contains(*path) || OPTIONAL.contains(path),
                "schema::FIELDS names {path}, which no default writes"
            );
        }
    }
}
