//! The axisymmetric subspace of a cyclically symmetric train, where the averaged model's exact
//! step is taken at a third of the size.
//!
//! With equally spaced, equal planets whose bearings carry equal loads, the mean system commutes
//! with the cyclic permutation of the planets (each in its own frame) and the matching rotation
//! of the central members' translations. Its coordinates then split into invariant subspaces
//! (Lin & Parker 1999, J. Vib. Acoust. 121: the rotational, translational and planet modes): the
//! axisymmetric one is spanned by every central member's rotation and, per stage, the planets'
//! radial, tangential and rotational coordinates moving together (9 + 6 coordinates of 19 +
//! 3(N+M)), and the torques, the centrifugal force and the losses act in it only. Motion in it
//! stays in it and motion outside it does not reach it, so the exact step of the 15 coordinates
//! is the exact step of the train for every state without the other part — the static solution
//! and everything the torques drive from it. The invariance is checked on every assembly
//! (pin-position errors, unequal backlash or unequal bearing loads break it): where it fails,
//! the whole system's step is taken. Motion outside the subspace (after a resolved stretch,
//! whose mesh excitation is not axisymmetric) is free vibration, stepped apart until it has
//! decayed (`Simulator::reduced_step`).

use crate::model::assembly::PlanetFilm;
use crate::model::dofs::THETA;
use crate::model::{PlanetSupport, StageId, System};
use crate::solve::galpha::LinearModel;
use nalgebra::{DMatrix, DVector};

/// Central members' rotations: the first reduced coordinates.
const CENTRAL: usize = 9;

/// Relative residual of the invariance below which the subspace counts as invariant (the
/// reference train's is 3e-16: round-off).
const INVARIANCE_TOLERANCE: f64 = 1e-11;
/// Motion outside the subspace below this share of the state counts as round-off and is left
/// out of the step (the static solution's is ≈ 1e-17).
pub(super) const COMPLEMENT_TOLERANCE: f64 = 1e-12;

/// Orthonormal basis of the axisymmetric subspace: per column, its coordinates (each with the
/// weight 1/√count).
pub(super) struct Axisymmetric {
    columns: Vec<Vec<usize>>,
    weights: Vec<f64>,
    /// The coordinates in no column (the central members' translations).
    translations: Vec<usize>,
    /// Per coordinate, its column and weight (None: outside every column), for `lift`.
    placement: Vec<Option<(usize, f64)>>,
    n: usize,
}

impl Axisymmetric {
    /// The subspace of `sys`, if the mean system (`model`) and every force basis leave it
    /// invariant.
    pub(super) fn of(
        sys: &System,
        model: &LinearModel,
        bases: &[&DVector<f64>],
    ) -> Option<Axisymmetric> {
        let l = &sys.layout;
        let mut columns: Vec<Vec<usize>> = [
            l.sun1 + THETA,
            l.ring1 + THETA,
            l.carrier + THETA,
            l.g1,
            l.f1,
            l.sun2 + THETA,
            l.ring2 + THETA,
            l.g2,
            l.f2,
        ]
        .iter()
        .map(|&i| vec![i])
        .collect();
        for planets in [&l.planets1, &l.planets2] {
            for axis in 0..3 {
                columns.push(planets.iter().map(|p| p + axis).collect());
            }
        }
        let weights: Vec<f64> = columns
            .iter()
            .map(|c| 1.0 / (c.len() as f64).sqrt())
            .collect();
        let n = model.mass.len();
        let translations = (0..n)
            .filter(|i| !columns.iter().any(|c| c.contains(i)))
            .collect();
        let mut placement = vec![None; n];
        for (c, (col, w)) in columns.iter().zip(&weights).enumerate() {
            for &i in col {
                placement[i] = Some((c, *w));
            }
        }
        let basis = Axisymmetric {
            columns,
            weights,
            translations,
            placement,
            n,
        };
        basis.is_invariant(model, bases).then_some(basis)
    }

    /// Number of reduced coordinates.
    pub(super) fn dim(&self) -> usize {
        self.columns.len()
    }

    /// Whether M, C and K map the subspace and its orthogonal complement into themselves and
    /// every basis force lies in the subspace. M is diagonal: equal masses on every column's
    /// coordinates make it commute with the projection.
    fn is_invariant(&self, model: &LinearModel, bases: &[&DVector<f64>]) -> bool {
        let equal_masses = self.columns.iter().all(|c| {
            let m0 = model.mass[c[0]];
            c.iter().all(|&i| model.mass[i] == m0)
        });
        if !equal_masses {
            return false;
        }
        let invariant = |a: &DMatrix<f64>| {
            let av = self.right(a);
            let vta = self.left(a);
            let reduced = self.left(&av);
            // (I − P) A V and Vᵀ A (I − P) = Vᵀ A − (Vᵀ A V) Vᵀ.
            let mut outside = av.clone();
            let mut lifted = DVector::zeros(self.n);
            for c in 0..self.dim() {
                self.lift(&reduced.column(c).into_owned(), &mut lifted);
                let mut col = outside.column_mut(c);
                col -= &lifted;
            }
            let mut across = vta.clone();
            for r in 0..self.dim() {
                self.lift(&reduced.row(r).transpose(), &mut lifted);
                let mut row = across.row_mut(r);
                row -= lifted.transpose();
            }
            let scale = av.norm().max(vta.norm());
            scale == 0.0
                || (outside.norm() <= INVARIANCE_TOLERANCE * scale
                    && across.norm() <= INVARIANCE_TOLERANCE * scale)
        };
        let mut xi = DVector::zeros(self.dim());
        let mut lifted = DVector::zeros(self.n);
        invariant(&model.stiffness)
            && invariant(&model.damping)
            && bases.iter().all(|b| {
                self.project(b, &mut xi);
                self.lift(&xi, &mut lifted);
                (*b - &lifted).norm() <= INVARIANCE_TOLERANCE * b.norm()
            })
    }

    /// Index of the reduced coordinate of stage `stage`'s planets along `axis` (0 ζ, 1 η, 2 θ).
    fn planet_coordinate(stage: usize, axis: usize) -> usize {
        CENTRAL + 3 * stage + axis
    }

    /// A V (n × r).
    fn right(&self, a: &DMatrix<f64>) -> DMatrix<f64> {
        let mut out = DMatrix::zeros(a.nrows(), self.dim());
        for (c, (col, w)) in self.columns.iter().zip(&self.weights).enumerate() {
            for &i in col {
                out.column_mut(c).axpy(*w, &a.column(i), 1.0);
            }
        }
        out
    }

    /// Vᵀ A (r × columns of A).
    fn left(&self, a: &DMatrix<f64>) -> DMatrix<f64> {
        let mut out = DMatrix::zeros(self.dim(), a.ncols());
        for (c, (col, w)) in self.columns.iter().zip(&self.weights).enumerate() {
            for &i in col {
                for j in 0..a.ncols() {
                    out[(c, j)] += w * a[(i, j)];
                }
            }
        }
        out
    }

    /// The mass (diagonal), damping and stiffness of the motion in the subspace.
    pub(super) fn reduce(&self, model: &LinearModel) -> (DVector<f64>, DMatrix<f64>, DMatrix<f64>) {
        let mass =
            DVector::from_iterator(self.dim(), self.columns.iter().map(|c| model.mass[c[0]]));
        let damping = self.left(&self.right(&model.damping));
        let stiffness = self.left(&self.right(&model.stiffness));
        (mass, damping, stiffness)
    }

    /// ξ = Vᵀ x. (On slices: nalgebra's element access checks bounds at every entry, and this
    /// and `lift` run twice per averaged step.)
    pub(super) fn project(&self, x: &DVector<f64>, xi: &mut DVector<f64>) {
        let x = x.as_slice();
        for ((col, w), out) in self
            .columns
            .iter()
            .zip(&self.weights)
            .zip(xi.as_mut_slice())
        {
            *out = w * col.iter().map(|&i| x[i]).sum::<f64>();
        }
    }

    /// x = V ξ (zero outside the subspace).
    pub(super) fn lift(&self, xi: &DVector<f64>, x: &mut DVector<f64>) {
        let xi = xi.as_slice();
        for (out, place) in x.as_mut_slice().iter_mut().zip(&self.placement) {
            *out = match *place {
                Some((c, w)) => w * xi[c],
                None => 0.0,
            };
        }
    }

    /// Whether the motion (d, v) outside the subspace is round-off: at most
    /// `COMPLEMENT_TOLERANCE` of the largest coordinate, the velocity counted in the
    /// displacement units of `time_scale` (1/ω0 of the step). Outside the subspace are the
    /// translations of the central members and the planets' departures from their stage's
    /// mean.
    pub(super) fn outside_negligible(
        &self,
        d: &DVector<f64>,
        v: &DVector<f64>,
        time_scale: f64,
    ) -> bool {
        // After a subspace step the state is a lift, exactly: nothing to measure.
        let exact = |x: &DVector<f64>| {
            let x = x.as_slice();
            self.translations.iter().all(|&i| x[i] == 0.0)
                && self.columns.iter().all(|col| {
                    let first = x[col[0]];
                    col[1..].iter().all(|&i| x[i] == first)
                })
        };
        if exact(d) && exact(v) {
            return true;
        }
        let scale = d
            .iter()
            .map(|x| x.abs())
            .chain(v.iter().map(|x| x.abs() * time_scale))
            .fold(0.0, f64::max);
        let bound = COMPLEMENT_TOLERANCE * scale;
        let small = |x: f64, y: f64| x.abs() <= bound && y.abs() * time_scale <= bound;
        self.translations.iter().all(|&i| small(d[i], v[i]))
            && self.columns.iter().all(|col| {
                let k = col.len() as f64;
                let (sum_d, sum_v) = col
                    .iter()
                    .fold((0.0, 0.0), |(a, b), &i| (a + d[i], b + v[i]));
                col.iter()
                    .all(|&i| small(d[i] - sum_d / k, v[i] - sum_v / k))
            })
    }
}

/// How the films of the planet bearings and the rotating frame, which follow the speed and the
/// load, act on the axisymmetric motion: through a few combinations y = Y ξ of the reduced
/// coordinates, per journal-bearing stage the deflection δ = B_s ξ its planets share (B_s = b_p V
/// for every planet p) and, with the gyroscopic terms, the differential planets' (ζ, η). Against
/// the assembled reference, the reduced stiffness and damping differ by Yᵀ ΔK_y Y and Yᵀ ΔC_y Y,
/// ΔK_y = diag(N ΔK_1, M ΔK_2, −m(Ω² − Ω_a²) I), ΔC_y = diag(N ΔD_1, M ΔD_2, 2m(Ω − Ω_a) J): the
/// force γ = −(ΔK_y y + ΔC_y ẏ) on the inputs Yᵀ carries them.
pub(super) struct FilmCoupling {
    /// Rows of Y (each a reduced vector), in the order of γ.
    rows: Vec<DVector<f64>>,
    /// The journal-bearing stages with their planet count and reference film.
    stages: Vec<(usize, f64, PlanetFilm)>,
    /// With the gyroscopic terms: the differential planet mass and the reference speed.
    rotating_frame: Option<(f64, f64)>,
}

impl FilmCoupling {
    pub(super) fn of(sys: &System, basis: &Axisymmetric, carrier_speed: f64) -> FilmCoupling {
        let r = basis.dim();
        let mut rows = Vec::new();
        let mut stages = Vec::new();
        if sys.config.planet_support == PlanetSupport::Journal {
            for (index, id) in [StageId::Differential, StageId::Encased]
                .into_iter()
                .enumerate()
            {
                let Some(pb) = sys.planet_bearings.iter().find(|b| b.stage == id) else {
                    continue;
                };
                let count = sys.planet_bearings.iter().filter(|b| b.stage == id).count();
                let b = basis.right(&pb.b);
                rows.push(b.row(0).transpose());
                rows.push(b.row(1).transpose());
                let film = PlanetFilm {
                    k: pb.k,
                    d: pb.d,
                    eccentricity: pb.eccentricity.unwrap_or(f64::NAN),
                    journal_speed: pb.journal_speed,
                    static_load: pb.static_load,
                };
                stages.push((index, count as f64, film));
            }
        }
        let rotating_frame = sys.config.gyroscopic.then(|| {
            for axis in 0..2 {
                let mut e = DVector::zeros(r);
                e[Axisymmetric::planet_coordinate(0, axis)] = 1.0;
                rows.push(e);
            }
            let mass = sys.mass[(sys.layout.planets1[0], sys.layout.planets1[0])];
            (mass, carrier_speed)
        });
        FilmCoupling {
            rows,
            stages,
            rotating_frame,
        }
    }

    /// Number of fed-back inputs q.
    pub(super) fn len(&self) -> usize {
        self.rows.len()
    }

    /// The input columns Yᵀ.
    pub(super) fn inputs(&self) -> &[DVector<f64>] {
        &self.rows
    }

    /// Largest relative change of a film's stiffness or damping against the reference
    /// (Frobenius norms).
    pub(super) fn deviation(&self, films: &[PlanetFilm; 2]) -> f64 {
        self.stages
            .iter()
            .map(|(s, _, reference)| {
                let f = &films[*s];
                let k = (f.k - reference.k).norm() / reference.k.norm();
                let d = (f.d - reference.d).norm() / reference.d.norm();
                k.max(d)
            })
            .fold(0.0, f64::max)
    }

    /// The feedback Λ = [ΔK_y | ΔC_y] (q × 2q row-major) of the films `films` at carrier speed
    /// Ω: γ = −(ΔK_y y + ΔC_y y'). All zero at the reference.
    pub(super) fn feedback(&self, films: &[PlanetFilm; 2], omega: f64, out: &mut Vec<f64>) {
        let q = self.len();
        out.clear();
        out.resize(q * 2 * q, 0.0);
        let mut put = |row: usize, col: usize, stiffness: f64, damping: f64| {
            out[row * 2 * q + col] = stiffness;
            out[row * 2 * q + q + col] = damping;
        };
        let mut row = 0;
        for (s, count, reference) in &self.stages {
            let dk = (films[*s].k - reference.k) * *count;
            let dd = (films[*s].d - reference.d) * *count;
            for i in 0..2 {
                for j in 0..2 {
                    put(row + i, row + j, dk[(i, j)], dd[(i, j)]);
                }
            }
            row += 2;
        }
        if let Some((mass, reference)) = self.rotating_frame {
            let centripetal = -mass * (omega * omega - reference * reference);
            let coriolis = 2.0 * mass * (omega - reference);
            put(row, row, centripetal, 0.0);
            put(row + 1, row + 1, centripetal, 0.0);
            put(row, row + 1, 0.0, -coriolis);
            put(row + 1, row, 0.0, coriolis);
        }
    }
}
