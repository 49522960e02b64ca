//! Campbell (interference) diagram: the damped natural frequencies of the train over the input
//! speed — speed-dependent through the oil films — against the mesh-frequency lines of both
//! stages and their harmonics, with every crossing listed (speed, frequency, order, stage, mode,
//! class, damping ratio). CSV and a PNG/SVG figure in the house style of the studies.
//!
//! A mode is an oscillatory damped root (`modes::damped_modes`, the `damped_oscillatory` list of
//! `edgt modes`) followed from speed to speed by its shape (`tracking`: mass-weighted MAC,
//! one-to-one assignment), not by its rank in frequency, so a line is one physical mode through
//! veerings and crossings. Its frequency, damping ratio −Re λ/|λ| and class are those of its root
//! at each speed. Theory manual §19.

mod tracking;

pub use tracking::MIN_MAC;

use super::plot::{FONT, PlotError, SIZE, colour, register_fonts};
use crate::model::{Gearbox, ModelConfig, OperatingPoint, assemble, kinematics, modes};
use nalgebra::DVector;
use num_complex::Complex64;
use plotters::prelude::*;
use plotters::style::FontStyle;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// A tracked mode at one speed: the numbers of its damped root there.
#[derive(Debug, Clone, PartialEq)]
pub struct ModePoint {
    /// Damped frequency |Im λ|/2π [Hz].
    pub frequency_hz: f64,
    /// |λ|/2π [Hz].
    pub natural_frequency_hz: f64,
    /// −Re λ/|λ|.
    pub damping_ratio: f64,
    /// Class of the root's shape at this speed (`modes::classify_eigenspace`).
    pub class: &'static str,
    /// MAC of the shape with the mode's shape at the previous speed (`None` at its first).
    pub mac_to_previous: Option<f64>,
}

/// One damped mode followed over the speeds by its shape.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellMode {
    /// One entry per speed of the diagram; `None` where the mode is not an oscillatory root of
    /// the train (before it begins, after it ends: a mode lives over one contiguous range).
    pub points: Vec<Option<ModePoint>>,
}

impl CampbellMode {
    /// Its point at speed index `j`, if it lives there.
    pub fn at(&self, j: usize) -> Option<&ModePoint> {
        self.points.get(j).and_then(Option::as_ref)
    }
}

/// A mode's frequency meeting an excitation line.
#[derive(Debug, Clone, PartialEq)]
pub struct Crossing {
    pub speed_rpm: f64,
    pub frequency_hz: f64,
    /// Harmonic order of the mesh frequency (1 = the mesh frequency itself).
    pub order: usize,
    /// "differential" or "encased".
    pub stage: &'static str,
    /// Index of the mode in `Campbell::modes` (from 0).
    pub mode: usize,
    /// The mode's class at the grid speed nearer the crossing.
    pub class: &'static str,
    /// The mode's damping ratio interpolated linearly to the crossing speed.
    pub damping_ratio: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Campbell {
    pub speeds_rpm: Vec<f64>,
    pub modes: Vec<CampbellMode>,
    /// Mesh frequencies [Hz] of the differential and the encased stage at each speed.
    pub mesh_frequency_hz: [Vec<f64>; 2],
    pub orders: usize,
    pub crossings: Vec<Crossing>,
    /// The assemblies' notes (e.g. the low-speed hold of the bearing coefficients), the speeds
    /// at which the train is unstable, each once, and where modes begin or end between speeds.
    pub notes: Vec<String>,
}

#[derive(Debug, thiserror::Error)]
pub enum CampbellError {
    #[error("at {speed_rpm} r/min: {message}")]
    Point { speed_rpm: f64, message: String },
    #[error("{0}")]
    Speeds(String),
    /// The progress callback of [`campbell_with`] stopped the diagram.
    #[error("the Campbell diagram was interrupted at {speed_rpm} r/min")]
    Interrupted { speed_rpm: f64 },
}

/// A mode being followed: its index in the diagram and its latest shape.
struct Live {
    mode: usize,
    shape: DVector<Complex64>,
}

/// The diagram at `speeds_rpm` (ascending, at least two) with the rated power's torques.
pub fn campbell(
    gb: &Gearbox,
    config: &ModelConfig,
    speeds_rpm: &[f64],
    power: f64,
    orders: usize,
) -> Result<Campbell, CampbellError> {
    campbell_with(gb, config, speeds_rpm, power, orders, &mut |_| true)
}

/// Like [`campbell`], `progress` hearing the fraction of the speeds done after each speed (the
/// last call with 1); when it returns false the diagram stops there with
/// [`CampbellError::Interrupted`].
pub fn campbell_with(
    gb: &Gearbox,
    config: &ModelConfig,
    speeds_rpm: &[f64],
    power: f64,
    orders: usize,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<Campbell, CampbellError> {
    if speeds_rpm.len() < 2 || speeds_rpm.windows(2).any(|w| !(w[1] > w[0])) {
        return Err(CampbellError::Speeds(
            "the speeds must be at least two, ascending".into(),
        ));
    }
    let fail = |speed_rpm: f64, message: String| CampbellError::Point { speed_rpm, message };
    let n_speeds = speeds_rpm.len();
    let mut modes: Vec<CampbellMode> = vec![];
    let mut live: Vec<Live> = vec![];
    let mut mesh = [vec![], vec![]];
    let mut notes: Vec<String> = vec![];
    // Where modes end and begin, in the order of the speeds.
    let mut events: Vec<String> = vec![];
    for (j, &rpm) in speeds_rpm.iter().enumerate() {
        if !progress(j as f64 / n_speeds as f64) {
            return Err(CampbellError::Interrupted { speed_rpm: rpm });
        }
        let op = OperatingPoint::from_power(gb, rpm, power);
        let sys = assemble(gb, config, &op).map_err(|e| fail(rpm, e.to_string()))?;
        let an = modes::analyse(&sys).map_err(|e| fail(rpm, e.to_string()))?;
        let roots = modes::damped_modes(&sys, &an).map_err(|e| fail(rpm, e.to_string()))?;
        // Once per kind of note (the first 40 characters), at the first speed it appears.
        for n in &sys.notes {
            let kind: String = n.chars().take(40).collect();
            if !notes.iter().any(|m| m.starts_with(&kind)) {
                notes.push(format!("{n} (from {rpm} r/min)"));
            }
        }
        if an.unstable {
            notes.push(format!(
                "unstable at {rpm} r/min (a damped root with positive real part)"
            ));
        }
        let (f1, f2) = kinematics::mesh_frequencies(gb, op.input_speed);
        mesh[0].push(f1);
        mesh[1].push(f2);

        let previous: Vec<&DVector<Complex64>> = live.iter().map(|l| &l.shape).collect();
        let score = tracking::mac_matrix(&previous, &roots, &sys.mass);
        let assigned = tracking::assign_max(&score);
        let mut mode_of_root: Vec<Option<(usize, f64)>> = vec![None; roots.len()];
        for (a, r) in assigned.iter().enumerate() {
            match *r {
                Some(r) if score[(a, r)] >= MIN_MAC => {
                    mode_of_root[r] = Some((live[a].mode, score[(a, r)]))
                }
                _ => events.push(format!(
                    "mode {} ends at {} r/min",
                    live[a].mode,
                    speeds_rpm[j - 1]
                )),
            }
        }
        let mut next = Vec::with_capacity(roots.len());
        for (r, root) in roots.iter().enumerate() {
            let (mode, mac) = match mode_of_root[r] {
                Some((mode, mac)) => (mode, Some(mac)),
                None => {
                    modes.push(CampbellMode {
                        points: vec![None; n_speeds],
                    });
                    if j > 0 {
                        let best = (0..live.len())
                            .max_by(|&a, &b| score[(a, r)].total_cmp(&score[(b, r)]));
                        let why = match best {
                            Some(a) if score[(a, r)] >= MIN_MAC => format!(
                                "best MAC {:.2}, with mode {}, which follows another root",
                                score[(a, r)],
                                live[a].mode
                            ),
                            Some(a) => format!("best MAC {:.2}", score[(a, r)]),
                            None => "no mode at the previous speed".into(),
                        };
                        events.push(format!(
                            "mode {} begins at {rpm} r/min ({why})",
                            modes.len() - 1
                        ));
                    }
                    (modes.len() - 1, None)
                }
            };
            modes[mode].points[j] = Some(ModePoint {
                frequency_hz: root.root.frequency_hz,
                natural_frequency_hz: root.root.natural_frequency_hz,
                damping_ratio: root.root.damping_ratio,
                class: root.class.class,
                mac_to_previous: mac,
            });
            next.push(Live {
                mode,
                shape: root.shape.clone(),
            });
        }
        live = next;
    }
    if !events.is_empty() {
        notes.push(format!(
            "modes are followed by the MAC of their damped shapes between neighbouring speeds, \
             assigned one to one; a mode ends where it gets no root of the next speed with MAC \
             >= {MIN_MAC} (its roots turned overdamped, or its shape changed within one speed \
             step), and a root that gets no mode of the previous speed begins a new one (roots \
             that turned oscillatory, or a shape unlike every previous one): {}",
            events.join("; ")
        ));
    }
    let crossings = crossings(&modes, speeds_rpm, &mesh, orders);
    // The last call says the diagram is complete; stopping it then loses nothing computed.
    progress(1.0);
    Ok(Campbell {
        speeds_rpm: speeds_rpm.to_vec(),
        modes,
        mesh_frequency_hz: mesh,
        orders,
        crossings,
        notes,
    })
}

/// Where each mode's damped frequency meets an order of a mesh frequency, linearly
/// interpolated between neighbouring speeds at which the mode lives; sorted by speed.
fn crossings(
    modes: &[CampbellMode],
    speeds_rpm: &[f64],
    mesh: &[Vec<f64>; 2],
    orders: usize,
) -> Vec<Crossing> {
    let mut crossings = vec![];
    for (k, m) in modes.iter().enumerate() {
        for (st, stage) in ["differential", "encased"].into_iter().enumerate() {
            for order in 1..=orders {
                let line = |j: usize| order as f64 * mesh[st][j];
                for j in 0..speeds_rpm.len() - 1 {
                    let (Some(p0), Some(p1)) = (m.at(j), m.at(j + 1)) else {
                        continue;
                    };
                    let (g0, g1) = (p0.frequency_hz - line(j), p1.frequency_hz - line(j + 1));
                    if g0 == 0.0 || g0.signum() != g1.signum() {
                        let t = if g0 == g1 { 0.0 } else { g0 / (g0 - g1) };
                        let lerp = |a: f64, b: f64| a + t * (b - a);
                        crossings.push(Crossing {
                            speed_rpm: lerp(speeds_rpm[j], speeds_rpm[j + 1]),
                            frequency_hz: lerp(line(j), line(j + 1)),
                            order,
                            stage,
                            mode: k,
                            class: if t <= 0.5 { p0.class } else { p1.class },
                            damping_ratio: lerp(p0.damping_ratio, p1.damping_ratio),
                        });
                    }
                }
            }
        }
    }
    crossings.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    crossings
}

impl Campbell {
    /// Tidy CSV: one row per speed and line (`mode_<k>`, k the index in `modes` from 0, at the
    /// speeds where the mode lives; `<stage>_order_<h>`), then the crossings.
    pub fn csv(&self) -> String {
        let mut s = String::from(
            "kind,name,class,speed_rpm,frequency_hz,natural_frequency_hz,damping_ratio,mac_to_previous\n",
        );
        for (j, rpm) in self.speeds_rpm.iter().enumerate() {
            for (k, m) in self.modes.iter().enumerate() {
                if let Some(p) = m.at(j) {
                    s.push_str(&format!(
                        "mode,mode_{k},{},{rpm},{},{},{},{}\n",
                        p.class,
                        p.frequency_hz,
                        p.natural_frequency_hz,
                        p.damping_ratio,
                        p.mac_to_previous.map_or(String::new(), |x| x.to_string())
                    ));
                }
            }
            for (st, stage) in ["differential", "encased"].into_iter().enumerate() {
                for h in 1..=self.orders {
                    s.push_str(&format!(
                        "excitation,{stage}_order_{h},,{rpm},{},,,\n",
                        h as f64 * self.mesh_frequency_hz[st][j]
                    ));
                }
            }
        }
        for c in &self.crossings {
            s.push_str(&format!(
                "crossing,mode_{}_{}_order_{},{},{},{},,{},\n",
                c.mode, c.stage, c.order, c.class, c.speed_rpm, c.frequency_hz, c.damping_ratio
            ));
        }
        s
    }

    /// Writes `{stem}.png` and `{stem}.svg`: each tracked mode in its own colour (cycling through
    /// the palette) with its index in `modes` at the right end of its line, the excitation lines
    /// black (differential solid, encased dashed; the order at the line's end), crossings as
    /// dots, the frequency axis up to the highest excitation line.
    pub fn plot(&self, stem: &Path, title: &str) -> Result<(), PlotError> {
        register_fonts();
        let png = stem.with_extension("png");
        let svg = stem.with_extension("svg");
        if let Err(source) = self.draw(BitMapBackend::new(&png, SIZE).into_drawing_area(), title) {
            return Err(PlotError::Png { path: png, source });
        }
        if let Err(source) = self.draw(SVGBackend::new(&svg, SIZE).into_drawing_area(), title) {
            return Err(PlotError::Svg { path: svg, source });
        }
        Ok(())
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: DrawingArea<DB, plotters::coord::Shift>,
        title: &str,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        root.fill(&WHITE)?;
        let (x0, x1) = (self.speeds_rpm[0], *self.speeds_rpm.last().unwrap_or(&1.0));
        let top = ((0..2)
            .flat_map(|st| self.mesh_frequency_hz[st].iter())
            .fold(0.0f64, |a, &b| a.max(b))
            * self.orders as f64
            * 1.05)
            .max(1.0);
        let mut chart = ChartBuilder::on(&root)
            .caption(title, (FONT, 28).into_font().style(FontStyle::Bold))
            .margin(20)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, 0.0..top)?;
        chart
            .configure_mesh()
            .x_desc("input speed [r/min]")
            .y_desc("damped natural frequency [Hz]")
            .label_style((FONT, 15))
            .axis_desc_style((FONT, 17))
            .light_line_style(TRANSPARENT)
            .bold_line_style(RGBColor(220, 220, 220))
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_label_formatter(&|y| format!("{y:.0}"))
            .draw()?;
        // Labels sit just left of and above a line's right end, inside the plot.
        let label = |text: String, (x, y): (f64, f64), c: RGBColor| {
            let anchor = Pos::new(HPos::Right, VPos::Bottom);
            Text::new(text, (x, y), (FONT, 13).into_font().color(&c).pos(anchor))
        };
        // Modes that end at the same place (a repeated root's, or lines closer than the text)
        // share one label, "8, 9".
        let mut ends: Vec<((f64, f64), Vec<usize>)> = vec![];
        for (k, m) in self.modes.iter().enumerate() {
            let points: Vec<(f64, f64)> = (0..self.speeds_rpm.len())
                .filter_map(|j| m.at(j).map(|p| (self.speeds_rpm[j], p.frequency_hz)))
                .filter(|(_, f)| *f <= top)
                .collect();
            chart.draw_series(LineSeries::new(
                points.iter().copied(),
                colour(k).stroke_width(2),
            ))?;
            if let Some(&(x, y)) = points.last() {
                let near = |(ex, ey): (f64, f64)| {
                    (ex - x).abs() <= 0.02 * (x1 - x0) && (ey - y).abs() <= 0.012 * top
                };
                match ends.iter_mut().find(|(end, _)| near(*end)) {
                    Some((_, ks)) => ks.push(k),
                    None => ends.push(((x, y), vec![k])),
                }
            }
        }
        for (end, ks) in ends {
            let text = ks
                .iter()
                .map(|k| k.to_string())
                .collect::<Vec<_>>()
                .join(", ");
            chart.draw_series(std::iter::once(label(text, end, colour(ks[0]))))?;
        }
        for (st, stage) in ["differential", "encased"].into_iter().enumerate() {
            for h in 1..=self.orders {
                let points: Vec<(f64, f64)> = self
                    .speeds_rpm
                    .iter()
                    .zip(&self.mesh_frequency_hz[st])
                    .map(|(&n, &f)| (n, h as f64 * f))
                    .filter(|(_, f)| *f <= top)
                    .collect();
                let style = BLACK.stroke_width(2);
                let series = if st == 0 {
                    chart.draw_series(LineSeries::new(points.iter().copied(), style))?
                } else {
                    chart.draw_series(DashedLineSeries::new(
                        points.iter().copied(),
                        12,
                        6,
                        style,
                    ))?
                };
                if h == 1 {
                    series
                        .label(format!("{stage} mesh frequency × 1..{}", self.orders))
                        .legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2))
                        });
                }
                // The order at nine tenths of the line, clear of the modes' labels at the end.
                if let Some(&at) = points.get(points.len() * 9 / 10) {
                    chart.draw_series(std::iter::once(label(
                        format!("{}×{h}", if st == 0 { "D" } else { "E" }),
                        at,
                        BLACK,
                    )))?;
                }
            }
        }
        chart.draw_series(
            self.crossings
                .iter()
                .filter(|c| c.frequency_hz <= top)
                .map(|c| Circle::new((c.speed_rpm, c.frequency_hz), 3, BLACK.filled())),
        )?;
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font((FONT, 15))
            .position(SeriesLabelPosition::UpperLeft)
            .draw()?;
        root.present()
    }
}
