//! Named degrees of freedom: 19 + 3(N+M) (docs/model.md §1).
//!
//! Order: s1, r1, H (x, y, θ each; carrier frame), the N differential planets (ζ radial, η
//! tangential, θ), g1, f1 (θ), s2, r2 (x, y, θ; fixed frame), the M star planets (ζ, η, θ), g2, f2 (θ).
//! Every torsional coordinate is an absolute angle perturbation [rad] (decision 9); translations are in m.
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

/// Start indices of every body's coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    pub sun1: usize,
    pub ring1: usize,
    pub carrier: usize,
    pub planets1: Vec<usize>,
    pub g1: usize,
    pub f1: usize,
    pub sun2: usize,
    pub ring2: usize,
    pub planets2: Vec<usize>,
    pub g2: usize,
    pub f2: usize,
    pub names: Vec<String>,
    pub units: Vec<&'static str>,
}

/// Offsets inside a three-coordinate body.
pub const X: usize = 0;
pub const Y: usize = 1;
pub const THETA: usize = 2;

/// Appends named coordinates.
#[derive(Default)]
struct Names {
    names: Vec<String>,
    units: Vec<&'static str>,
}

impl Names {
    /// A body with two translations and a rotation; returns its start index.
    fn body3(&mut self, label: &str, a: &str, b: &str) -> usize {
        let start = self.names.len();
        for (axis, unit) in [(a, "m"), (b, "m"), ("theta", "rad")] {
            self.names.push(format!("{label}.{axis}"));
            self.units.push(unit);
        }
        start
    }

    /// A torsion-only body; returns its index.
    fn body1(&mut self, label: &str) -> usize {
        self.names.push(format!("{label}.theta"));
        self.units.push("rad");
        self.names.len() - 1
    }
}

impl Layout {
    pub fn new(n_planets: usize, m_planets: usize) -> Layout {
        let mut n = Names::default();
        let sun1 = n.body3("s1", "x", "y");
        let ring1 = n.body3("r1", "x", "y");
        let carrier = n.body3("H", "x", "y");
        let planets1 = (1..=n_planets)
            .map(|i| n.body3(&format!("p{i}"), "zeta", "eta"))
            .collect();
        let g1 = n.body1("g1");
        let f1 = n.body1("f1");
        let sun2 = n.body3("s2", "x", "y");
        let ring2 = n.body3("r2", "x", "y");
        let planets2 = (1..=m_planets)
            .map(|j| n.body3(&format!("m{j}"), "zeta", "eta"))
            .collect();
        let g2 = n.body1("g2");
        let f2 = n.body1("f2");
        Layout {
            sun1,
            ring1,
            carrier,
            planets1,
            g1,
            f1,
            sun2,
            ring2,
            planets2,
            g2,
            f2,
            names: n.names,
            units: n.units,
        }
    }

    pub fn len(&self) -> usize {
        self.names.len()
    }

    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// Index of a DOF by name, e.g. `"p2.eta"`.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// Indices of all torsional coordinates.
    pub fn torsional(&self) -> Vec<usize> {
        (0..self.len())
            .filter(|&i| self.units[i] == "rad")
            .collect()
    }
}
