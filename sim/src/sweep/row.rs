//! A row of `sweep.csv`: one sample's variation and outcome, and its columns, declared once
//! ([`SweepRow::COLUMNS`]). The table drives the header, the CSV writer, the parser, the bound on
//! a row's size, the comparison of variations and the Python package's columns.

use crate::record::MAX_FIELD;
use kirchhoff_dynamics::certified::{Certificate, Hypotheses};

/// One sample's variation and outcome: a row of `sweep.csv`.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepRow {
    /// The sample's index.
    pub index: usize,
    /// Initial attitude error angle (rad) and axis.
    pub angle: f64,
    /// The axis of the attitude error.
    pub axis: [f64; 3],
    /// Initial position error (m).
    pub position: [f64; 3],
    /// Initial momentum.
    pub momentum: [f64; 6],
    /// Scale of the plant's `J` and `M` diagonals (roll, pitch, yaw; surge, sway, heave).
    pub inertia_scale: [f64; 6],
    /// Current (m/s).
    pub current: [f64; 3],
    /// Scale of the gains.
    pub gain_scale: f64,
    /// The error of the plant's centre of gravity (m).
    pub centre_of_gravity_error: [f64; 3],
    /// The error of the plant's centre of buoyancy (m).
    pub centre_of_buoyancy_error: [f64; 3],
    /// The error of the plant's buoyancy (N).
    pub buoyancy_error: f64,
    /// Whether it converged.
    pub converged: bool,
    /// The settling time (s), if it converged.
    pub settling_time: Option<f64>,
    /// Peak wrench magnitude: largest `|τ|` (N m) and `|f|` (N).
    pub peak_torque: f64,
    /// See `peak_torque`.
    pub peak_force: f64,
    /// The largest thrust magnitude of any thruster (N), for the realistic vehicle.
    pub peak_thrust: Option<f64>,
    /// Final position (m) and attitude (rad) errors.
    pub final_position_error: f64,
    /// See `final_position_error`.
    pub final_attitude_error: f64,
    /// The largest rise of `L_E` between consecutive samples (0 if none).
    pub largest_rise: f64,
    /// `L` at the initial state (about the controller's origin).
    pub initial_lyapunov: f64,
    /// The certified level `c*` of the sample's gains ([`CertifiedLevel`](kirchhoff_dynamics::certified::CertifiedLevel)).
    pub certified_level: f64,
    /// Whether the certificate's hypotheses hold for the sample's run ([`Hypotheses`]); `None`
    /// when its scenario could not be built.
    pub hypotheses: Option<Hypotheses>,
    /// Why the run failed, if it did.
    pub failure: Option<String>,
}

/// How a column reads and writes its field of a [`SweepRow`].
#[derive(Clone, Copy)]
enum Access {
    /// The sample's index.
    Index,
    /// A number of the variation: printed with a negative zero as `0`, compared bit for bit by
    /// [`SweepRow::same_variation`].
    Variation(fn(&SweepRow) -> f64, fn(&mut SweepRow, f64)),
    /// A number of the outcome.
    Number(fn(&SweepRow) -> f64, fn(&mut SweepRow, f64)),
    /// A number of the outcome that may be absent (an empty cell).
    Optional(fn(&SweepRow) -> Option<f64>, fn(&mut SweepRow, Option<f64>)),
    /// `yes` or `no`; without a setter, derived from the other fields (and checked when read).
    Flag(fn(&SweepRow) -> bool, Option<fn(&mut SweepRow, bool)>),
    /// The certificate's hypotheses ([`Hypotheses::name`]), empty when unknown.
    Hypotheses,
    /// Why the run failed: empty, or at most [`SweepRow::MAX_FAILURE`] bytes, last in the row.
    Failure,
}

/// One column of `sweep.csv`: its name and how it maps to the row.
#[derive(Clone, Copy)]
pub struct Column {
    /// The header's name.
    pub name: &'static str,
    access: Access,
}

/// The type of a column's values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColumnType {
    /// Numbers (the index among them).
    Number,
    /// `yes` or `no`.
    Flag,
    /// Text.
    Text,
}

/// A cell's value, typed (for the Python package's columns).
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A number (an absent one as NaN; the index as a number).
    Number(f64),
    /// A `yes`/`no` column.
    Flag(bool),
    /// A text column (`hypotheses`, `failure`).
    Text(String),
}

macro_rules! variation {
    ($name:literal, $($f:tt)+) => {
        Column { name: $name, access: Access::Variation(|r| r.$($f)+, |r, v| r.$($f)+ = v) }
    };
}
macro_rules! number {
    ($name:literal, $($f:tt)+) => {
        Column { name: $name, access: Access::Number(|r| r.$($f)+, |r, v| r.$($f)+ = v) }
    };
}
macro_rules! optional {
    ($name:literal, $($f:tt)+) => {
        Column { name: $name, access: Access::Optional(|r| r.$($f)+, |r, v| r.$($f)+ = v) }
    };
}

impl Column {
    /// The cell of `row`.
    fn cell(&self, row: &SweepRow) -> String {
        match self.access {
            Access::Index => row.index.to_string(),
            // `+ 0.0` prints a negative zero as 0
            Access::Variation(get, _) => format!("{:e}", get(row) + 0.0),
            Access::Number(get, _) => format!("{:e}", get(row)),
            Access::Optional(get, _) => get(row).map_or(String::new(), |x| format!("{x:e}")),
            Access::Flag(get, _) => if get(row) { "yes" } else { "no" }.into(),
            Access::Hypotheses => row.hypotheses.map_or("", Hypotheses::name).into(),
            Access::Failure => failure_cell(row.failure.as_deref().unwrap_or("")),
        }
    }

    /// Sets `row`'s field from a cell; `None` if the cell is not of the column's form.
    fn read(&self, row: &mut SweepRow, cell: &str) -> Option<()> {
        let num = |c: &str| c.parse::<f64>().ok();
        match self.access {
            Access::Index => row.index = cell.parse().ok()?,
            Access::Variation(_, set) | Access::Number(_, set) => set(row, num(cell)?),
            Access::Optional(_, set) => set(
                row,
                if cell.is_empty() {
                    None
                } else {
                    Some(num(cell)?)
                },
            ),
            Access::Flag(_, set) => {
                let v = match cell {
                    "yes" => true,
                    "no" => false,
                    _ => return None,
                };
                if let Some(set) = set {
                    set(row, v);
                }
            }
            Access::Hypotheses => {
                row.hypotheses = match cell {
                    "" => None,
                    h => Some(Hypotheses::from_name(h)?),
                }
            }
            Access::Failure => row.failure = (!cell.is_empty()).then(|| cell.to_string()),
        }
        Some(())
    }

    /// The most bytes the cell takes.
    const fn max_bytes(&self) -> usize {
        match self.access {
            Access::Index | Access::Variation(..) | Access::Number(..) | Access::Optional(..) => {
                MAX_FIELD
            }
            Access::Flag(..) => 3,
            Access::Hypotheses => Hypotheses::UnboundedLeverArm.name().len(),
            Access::Failure => SweepRow::MAX_FAILURE,
        }
    }

    /// The type of the column's values.
    pub fn ty(&self) -> ColumnType {
        match self.access {
            Access::Index | Access::Variation(..) | Access::Number(..) | Access::Optional(..) => {
                ColumnType::Number
            }
            Access::Flag(..) => ColumnType::Flag,
            Access::Hypotheses | Access::Failure => ColumnType::Text,
        }
    }

    /// The typed value of `row`'s cell.
    pub fn value(&self, row: &SweepRow) -> Value {
        match self.access {
            Access::Index => Value::Number(row.index as f64),
            Access::Variation(get, _) | Access::Number(get, _) => Value::Number(get(row)),
            Access::Optional(get, _) => Value::Number(get(row).unwrap_or(f64::NAN)),
            Access::Flag(get, _) => Value::Flag(get(row)),
            Access::Hypotheses | Access::Failure => Value::Text(self.cell(row)),
        }
    }
}

/// `failure` without commas, quotes or line breaks, and at most [`SweepRow::MAX_FAILURE`] bytes
/// (cut at a character boundary, marked by `…`).
fn failure_cell(failure: &str) -> String {
    let failure = failure.replace([',', '\n', '\r', '"'], " ");
    if failure.len() <= SweepRow::MAX_FAILURE {
        return failure;
    }
    let mut end = SweepRow::MAX_FAILURE - '…'.len_utf8();
    while !failure.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}…", &failure[..end])
}

impl SweepRow {
    /// The columns of `sweep.csv`, in order: the one declaration of its schema.
    pub const COLUMNS: &'static [Column] = &[
        Column {
            name: "index",
            access: Access::Index,
        },
        variation!("angle", angle),
        variation!("axis1", axis[0]),
        variation!("axis2", axis[1]),
        variation!("axis3", axis[2]),
        variation!("dx1", position[0]),
        variation!("dx2", position[1]),
        variation!("dx3", position[2]),
        variation!("pi1", momentum[0]),
        variation!("pi2", momentum[1]),
        variation!("pi3", momentum[2]),
        variation!("p1", momentum[3]),
        variation!("p2", momentum[4]),
        variation!("p3", momentum[5]),
        variation!("J1", inertia_scale[0]),
        variation!("J2", inertia_scale[1]),
        variation!("J3", inertia_scale[2]),
        variation!("M1", inertia_scale[3]),
        variation!("M2", inertia_scale[4]),
        variation!("M3", inertia_scale[5]),
        variation!("current1", current[0]),
        variation!("current2", current[1]),
        variation!("current3", current[2]),
        variation!("gain_scale", gain_scale),
        variation!("drg1", centre_of_gravity_error[0]),
        variation!("drg2", centre_of_gravity_error[1]),
        variation!("drg3", centre_of_gravity_error[2]),
        variation!("drb1", centre_of_buoyancy_error[0]),
        variation!("drb2", centre_of_buoyancy_error[1]),
        variation!("drb3", centre_of_buoyancy_error[2]),
        variation!("dB", buoyancy_error),
        Column {
            name: "converged",
            access: Access::Flag(|r| r.converged, Some(|r, v| r.converged = v)),
        },
        optional!("settling_time", settling_time),
        number!("peak_torque", peak_torque),
        number!("peak_force", peak_force),
        optional!("peak_thrust", peak_thrust),
        number!("final_position_error", final_position_error),
        number!("final_attitude_error", final_attitude_error),
        number!("largest_rise", largest_rise),
        number!("L0", initial_lyapunov),
        number!("c_star", certified_level),
        Column {
            name: "certified",
            access: Access::Flag(SweepRow::certified, None),
        },
        Column {
            name: "hypotheses",
            access: Access::Hypotheses,
        },
        Column {
            name: "failure",
            access: Access::Failure,
        },
    ];

    /// The most bytes of a failure a row keeps (longer messages are cut, marked by `…`).
    pub const MAX_FAILURE: usize = 400;

    /// The most bytes a row of `sweep.csv` takes, with its commas and line break.
    pub const MAX_BYTES: usize = {
        let mut n = 0;
        let mut i = 0;
        while i < Self::COLUMNS.len() {
            n += Self::COLUMNS[i].max_bytes() + 1;
            i += 1;
        }
        n
    };

    /// The header line of `sweep.csv`.
    pub fn header() -> String {
        Self::COLUMNS
            .iter()
            .map(|c| c.name)
            .collect::<Vec<_>>()
            .join(",")
    }

    /// The row as CSV (numbers as `{:e}`, which reads back exactly).
    pub fn csv(&self) -> String {
        Self::COLUMNS
            .iter()
            .map(|c| c.cell(self))
            .collect::<Vec<_>>()
            .join(",")
    }

    /// A row of `sweep.csv` read back: every cell of its column's form, and the line exactly
    /// what the row prints (so nothing was lost or altered, and the derived `certified` agrees).
    pub fn parse(line: &str) -> Option<Self> {
        let cells: Vec<&str> = line.split(',').collect();
        if cells.len() != Self::COLUMNS.len() {
            return None;
        }
        let mut row = Self::empty(0);
        for (c, cell) in Self::COLUMNS.iter().zip(&cells) {
            c.read(&mut row, cell)?;
        }
        (row.csv() == line).then_some(row)
    }

    /// A row of `index` with no variation and no outcome yet.
    pub(crate) fn empty(index: usize) -> Self {
        Self {
            index,
            angle: 0.0,
            axis: [0.0; 3],
            position: [0.0; 3],
            momentum: [0.0; 6],
            inertia_scale: [1.0; 6],
            current: [0.0; 3],
            gain_scale: 1.0,
            centre_of_gravity_error: [0.0; 3],
            centre_of_buoyancy_error: [0.0; 3],
            buoyancy_error: 0.0,
            converged: false,
            settling_time: None,
            peak_torque: 0.0,
            peak_force: 0.0,
            peak_thrust: None,
            final_position_error: f64::NAN,
            final_attitude_error: f64::NAN,
            largest_rise: 0.0,
            initial_lyapunov: f64::NAN,
            certified_level: f64::NAN,
            hypotheses: None,
            failure: None,
        }
    }

    /// Whether two rows are of the same sample of the same sweep: the same index and the same
    /// variation, bit for bit as printed (a negative zero as 0; the outcome is not compared).
    pub fn same_variation(&self, other: &Self) -> bool {
        self.index == other.index
            && Self::COLUMNS.iter().all(|c| match c.access {
                Access::Variation(get, _) => {
                    (get(self) + 0.0).to_bits() == (get(other) + 0.0).to_bits()
                }
                _ => true,
            })
    }

    /// The sample's certificate: `c*`, `L(0)` and the hypotheses' status.
    pub fn certificate(&self) -> Certificate {
        Certificate {
            level: self.certified_level,
            initial: self.initial_lyapunov,
            hypotheses: self.hypotheses,
        }
    }

    /// Whether the sample starts inside the sublevel set `{L < c*}` ([`Certificate::inside`]).
    pub fn inside(&self) -> bool {
        self.certificate().inside()
    }

    /// Whether the theorem certifies the sample's convergence: `L(0) < c*`, and the
    /// certificate's hypotheses hold for its run ([`Certificate::certifies`]).
    pub fn certified(&self) -> bool {
        self.certificate().certifies()
    }

    /// Whether the run ended at its horizon without converging (and without failing).
    pub fn unconverged_within_horizon(&self) -> bool {
        !self.converged && self.failure.is_none()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table gives the header the sweeps have always written (with `hypotheses` before
    /// `failure`), a row reads back as itself, and the size bound holds for the widest row.
    #[test]
    fn the_column_table_writes_reads_and_bounds_rows() {
        assert_eq!(
            SweepRow::header(),
            "index,angle,axis1,axis2,axis3,dx1,dx2,dx3,pi1,pi2,pi3,p1,p2,p3,J1,J2,J3,M1,M2,M3,\
             current1,current2,current3,gain_scale,drg1,drg2,drg3,drb1,drb2,drb3,dB,converged,\
             settling_time,peak_torque,peak_force,peak_thrust,final_position_error,\
             final_attitude_error,largest_rise,L0,c_star,certified,hypotheses,failure"
        );
        let wide = -1.2345678901234567e-300;
        let mut r = SweepRow::empty(usize::MAX);
        for c in SweepRow::COLUMNS {
            match c.access {
                Access::Variation(_, set) | Access::Number(_, set) => set(&mut r, wide),
                Access::Optional(_, set) => set(&mut r, Some(wide)),
                _ => {}
            }
        }
        r.initial_lyapunov = 1.0;
        r.certified_level = 2.0;
        r.hypotheses = Some(Hypotheses::UnboundedLeverArm);
        r.failure = Some("é, x\n".repeat(200));
        let line = r.csv();
        assert!(
            line.len() < SweepRow::MAX_BYTES,
            "{} >= {}",
            line.len(),
            SweepRow::MAX_BYTES
        );
        let back = SweepRow::parse(&line).expect("reads back");
        assert_eq!(back.csv(), line);
        assert!(back.same_variation(&r));
        // a flipped derived column, a wrong count and a bad status are refused
        assert!(SweepRow::parse(&line.replacen(",no,unbounded", ",yes,unbounded", 1)).is_none());
        assert!(SweepRow::parse(&line[..line.rfind(',').unwrap()]).is_none());
        assert!(SweepRow::parse(&line.replace("unbounded_lever_arm", "hold!")).is_none());
    }
}
