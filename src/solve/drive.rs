//! What drives a time integration: constant torques or a schedule file, plus an optional
//! quadratic propeller law on the load (used by `edgt simulate` and the studies).
//!
//! Schedule file: CSV with the header `time,input_torque,load_torque` (s, N·m, N·m), times
//! increasing from ≥ 0; the torques are linear between rows (applied as exact ramps) and held
//! before the first and after the last row. Empty lines and lines starting with `#` are skipped.

use std::path::Path;
use thiserror::Error;

pub const HEADER: &str = "time,input_torque,load_torque";

/// Why a schedule file was refused; `origin` names the file, `line` counts from 1.
#[derive(Debug, Error)]
pub enum ScheduleError {
    #[error("cannot read the schedule {path}: {source}")]
    Read {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{origin}: the schedule is empty; expected the header {HEADER}")]
    Empty { origin: String },
    #[error("{origin}, line {line}: the header is '{header}'; expected {HEADER}")]
    Header {
        origin: String,
        line: usize,
        header: String,
    },
    #[error("{origin}, line {line}: {count} values; expected 3 ({HEADER})")]
    FieldCount {
        origin: String,
        line: usize,
        count: usize,
    },
    #[error("{origin}, line {line}: {field} = '{text}' is not a finite number")]
    NotFinite {
        origin: String,
        line: usize,
        field: &'static str,
        text: String,
    },
    #[error("{origin}, line {line}: time = {time} is outside the allowed range: >= 0 s")]
    NegativeTime {
        origin: String,
        line: usize,
        time: f64,
    },
    #[error(
        "{origin}, line {line}: time = {time} is outside the allowed range: > {previous} s (times must increase)"
    )]
    NotIncreasing {
        origin: String,
        line: usize,
        time: f64,
        previous: f64,
    },
    #[error("{origin}: the schedule has a header but no rows")]
    NoRows { origin: String },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Schedule {
    /// (time, input torque, load torque) rows, times strictly increasing.
    rows: Vec<[f64; 3]>,
}

impl Schedule {
    pub fn load(path: &Path) -> Result<Schedule, ScheduleError> {
        let text = std::fs::read_to_string(path).map_err(|source| ScheduleError::Read {
            path: path.display().to_string(),
            source,
        })?;
        Schedule::parse(&text, &path.display().to_string())
    }

    pub fn parse(text: &str, origin: &str) -> Result<Schedule, ScheduleError> {
        let origin = || origin.to_string();
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let (n, header) = lines
            .next()
            .ok_or_else(|| ScheduleError::Empty { origin: origin() })?;
        let fields: Vec<&str> = header.split(',').map(str::trim).collect();
        if fields.join(",") != HEADER {
            return Err(ScheduleError::Header {
                origin: origin(),
                line: n,
                header: header.to_string(),
            });
        }
        let mut rows: Vec<[f64; 3]> = Vec::new();
        for (n, line) in lines {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            if cells.len() != 3 {
                return Err(ScheduleError::FieldCount {
                    origin: origin(),
                    line: n,
                    count: cells.len(),
                });
            }
            let mut row = [0.0; 3];
            for (k, (cell, name)) in cells
                .iter()
                .zip(["time", "input_torque", "load_torque"])
                .enumerate()
            {
                row[k] = cell
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| ScheduleError::NotFinite {
                        origin: origin(),
                        line: n,
                        field: name,
                        text: cell.to_string(),
                    })?;
            }
            match rows.last() {
                None if row[0] < 0.0 => {
                    return Err(ScheduleError::NegativeTime {
                        origin: origin(),
                        line: n,
                        time: row[0],
                    });
                }
                Some(prev) if row[0] <= prev[0] => {
                    return Err(ScheduleError::NotIncreasing {
                        origin: origin(),
                        line: n,
                        time: row[0],
                        previous: prev[0],
                    });
                }
                _ => {}
            }
            rows.push(row);
        }
        if rows.is_empty() {
            return Err(ScheduleError::NoRows { origin: origin() });
        }
        Ok(Schedule { rows })
    }

    /// Torques (input, load) at time t and their rates until the next row.
    pub fn at(&self, t: f64) -> ([f64; 2], [f64; 2]) {
        let r = &self.rows;
        let k = r.partition_point(|row| row[0] <= t);
        if k == 0 {
            return ([r[0][1], r[0][2]], [0.0; 2]);
        }
        if k == r.len() {
            let last = r[k - 1];
            return ([last[1], last[2]], [0.0; 2]);
        }
        let (a, b) = (r[k - 1], r[k]);
        let dt = b[0] - a[0];
        let rates = [(b[1] - a[1]) / dt, (b[2] - a[2]) / dt];
        let x = t - a[0];
        ([a[1] + rates[0] * x, a[2] + rates[1] * x], rates)
    }

    /// The first row time after t, if any.
    pub fn next_time(&self, t: f64) -> Option<f64> {
        self.rows.iter().map(|r| r[0]).find(|&s| s > t)
    }
}

/// What drives a simulation: a schedule or constant torques, plus an optional propeller law
/// T_L += K·ω_H·|ω_H| evaluated from the output speed averaged over the last control interval.
#[derive(Debug, Clone)]
pub struct Drive {
    pub schedule: Option<Schedule>,
    pub constant: [f64; 2],
    pub propeller: f64,
    pub control_interval: f64,
}

impl Drive {
    /// Constant torques (input, load) without a schedule or propeller law.
    pub fn constant(torques: [f64; 2]) -> Drive {
        Drive {
            schedule: None,
            constant: torques,
            propeller: 0.0,
            control_interval: f64::INFINITY,
        }
    }

    /// Torques and rates at t before the propeller law.
    pub fn base(&self, t: f64) -> ([f64; 2], [f64; 2]) {
        match &self.schedule {
            Some(s) => s.at(t),
            None => (self.constant, [0.0; 2]),
        }
    }

    /// End of the chunk that starts at t: the next schedule row, the next control instant
    /// (with a propeller law) or the end of the run.
    pub fn chunk_end(&self, t: f64, end: f64) -> f64 {
        let mut next = end;
        if let Some(s) = self.schedule.as_ref().and_then(|s| s.next_time(t)) {
            next = next.min(s);
        }
        if self.propeller != 0.0 {
            let k = (t / self.control_interval * (1.0 + 1e-12)).floor() + 1.0;
            next = next.min(k * self.control_interval);
        }
        next
    }

    /// Propeller torque at output speed ω [N·m].
    pub fn propeller_torque(&self, omega: f64) -> f64 {
        self.propeller * omega * omega.abs()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedules_interpolate_and_hold() {
        let s = Schedule::parse(
            "# ramp\ntime,input_torque,load_torque\n0,0,0\n1,10,-20\n3,10,0\n",
            "t",
        )
        .unwrap();
        assert_eq!(s.at(-1.0), ([0.0, 0.0], [0.0, 0.0]));
        assert_eq!(s.at(0.5), ([5.0, -10.0], [10.0, -20.0]));
        assert_eq!(s.at(2.0), ([10.0, -10.0], [0.0, 10.0]));
        assert_eq!(s.at(5.0), ([10.0, 0.0], [0.0, 0.0]));
        assert_eq!(s.next_time(1.0), Some(3.0));
        assert_eq!(s.next_time(3.0), None);
    }

    #[test]
    fn bad_schedules_name_line_and_field() {
        for (text, wanted) in [
            ("t,a,b\n0,1,1\n", "line 1: the header"),
            ("time,input_torque,load_torque\n0,1\n", "line 2: 2 values"),
            (
                "time,input_torque,load_torque\n0,x,1\n",
                "line 2: input_torque = 'x'",
            ),
            (
                "time,input_torque,load_torque\n0,1,1\n0,1,1\n",
                "line 3: time = 0",
            ),
            (
                "time,input_torque,load_torque\n-1,1,1\n",
                "line 2: time = -1",
            ),
            ("time,input_torque,load_torque\n", "no rows"),
            ("", "empty"),
        ] {
            let e = Schedule::parse(text, "f.csv").unwrap_err().to_string();
            assert!(e.contains(wanted), "{e}");
        }
    }
}
