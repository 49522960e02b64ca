//! Reduced operator and GMRES.
//!
//! The Schur complement onto the mesh coordinates, δ ↦ δ + H (κ ⋆ δ), and restarted GMRES on
//! it (buffers allocated once per solve).

use super::cmat::CMat;
use super::problem::{Grid, MeshData};
use super::{C, ZERO};

/// δ ↦ δ + H (κ ⋆ δ) on the half box (block-major, m per block).
///
/// The data are held split into real and imaginary parts so that the inner loops run over the
/// meshes as plain, vectorizable f64 loops: H_pq column-major, κ_s per stage over the index range
/// of that stage's meshes (zeros for any mesh of the other stage inside it: adding an exact zero
/// leaves every sum bit-identical to the per-mesh loop).
pub(super) struct Reduced {
    grid: Grid,
    m: usize,
    harmonics: usize,
    /// H_pq column-major per block: h_re[(hh m + j) m + i] = Re H_pq[i, j].
    h_re: Vec<f64>,
    h_im: Vec<f64>,
    /// κ_js of the stage-`st` meshes: kappa_re[st][(s − 1) m + j], zero for the other stage.
    kappa_re: [Vec<f64>; 2],
    kappa_im: [Vec<f64>; 2],
    /// The smallest index range holding the meshes of each stage (the meshes come stage by
    /// stage, so the two ranges do not overlap).
    stage_range: [std::ops::Range<usize>; 2],
}

/// A complex vector split into real and imaginary parts.
pub(super) struct Split {
    pub(super) re: Vec<f64>,
    pub(super) im: Vec<f64>,
}

impl Split {
    pub(super) fn zeros(len: usize) -> Split {
        Split {
            re: vec![0.0; len],
            im: vec![0.0; len],
        }
    }
}

impl Reduced {
    /// `h` holds the row-major m × m receptance of every half-box block (empty when only the
    /// coupling is needed).
    pub(super) fn new(grid: Grid, harmonics: usize, meshes: &[MeshData], h: &[C]) -> Reduced {
        let m = meshes.len();
        let mut h_re = vec![0.0; h.len()];
        let mut h_im = vec![0.0; h.len()];
        for (blk, hb) in h.chunks_exact(m * m).enumerate() {
            for i in 0..m {
                for j in 0..m {
                    let z = hb[i * m + j];
                    h_re[blk * m * m + j * m + i] = z.re;
                    h_im[blk * m * m + j * m + i] = z.im;
                }
            }
        }
        let mut kappa_re = [vec![0.0; harmonics * m], vec![0.0; harmonics * m]];
        let mut kappa_im = [vec![0.0; harmonics * m], vec![0.0; harmonics * m]];
        for (j, md) in meshes.iter().enumerate() {
            for s in 1..=harmonics {
                kappa_re[md.stage][(s - 1) * m + j] = md.kappa[s].re;
                kappa_im[md.stage][(s - 1) * m + j] = md.kappa[s].im;
            }
        }
        let stage_range = [0, 1].map(|st| {
            let mut of_stage = meshes.iter().enumerate().filter(|(_, md)| md.stage == st);
            match of_stage.next() {
                None => 0..0,
                Some((first, _)) => first..of_stage.next_back().map_or(first, |(j, _)| j) + 1,
            }
        });
        Reduced {
            grid,
            m,
            harmonics,
            stage_range,
            h_re,
            h_im,
            kappa_re,
            kappa_im,
        }
    }

    /// Mirrors the half box into the full box: δ_{−p,−q} = conj(δ_pq).
    fn expand(&self, x: &[C], full: &mut Split) {
        let g = self.grid;
        let m = self.m;
        for b in 0..g.nb {
            let (src, sign) = if b >= g.center {
                (b - g.center, 1.0)
            } else {
                (g.nb - 1 - b - g.center, -1.0)
            };
            for j in 0..m {
                let v = x[src * m + j];
                full.re[b * m + j] = v.re;
                full.im[b * m + j] = sign * v.im;
            }
        }
    }

    /// y_pq,j = Σ_{s≠0} κ_js δ_{p−s,q,j} (stage 1) or δ_{p,q−s,j} (stage 2), block hh.
    #[inline]
    fn coupling_block(&self, full: &Split, hh: usize, y: &mut Split) {
        let g = self.grid;
        let m = self.m;
        let b = g.center + hh;
        let (p, q) = g.pq(b);
        y.re[..m].iter_mut().for_each(|v| *v = 0.0);
        y.im[..m].iter_mut().for_each(|v| *v = 0.0);
        let (yr, yi) = (&mut y.re[..m], &mut y.im[..m]);
        for s in 1..=self.harmonics {
            let si = s as i32;
            for (st, pos, max, stride) in [(0, p, g.p as i32, g.nq), (1, q, g.q as i32, 1)] {
                let js = self.stage_range[st].clone();
                let (yr, yi) = (&mut yr[js.clone()], &mut yi[js.clone()]);
                let ks = (s - 1) * m + js.start..(s - 1) * m + js.end;
                let kr = &self.kappa_re[st][ks.clone()];
                let ki = &self.kappa_im[st][ks];
                let w = js.len();
                // κ δ_{−s} and conj(κ) δ_{+s}, in that order (as the scalar loop summed them).
                if pos - si >= -max {
                    let o = (b - s * stride) * m + js.start;
                    let (fr, fi) = (&full.re[o..o + w], &full.im[o..o + w]);
                    for j in 0..w {
                        yr[j] += kr[j] * fr[j] - ki[j] * fi[j];
                        yi[j] += kr[j] * fi[j] + ki[j] * fr[j];
                    }
                }
                if pos + si <= max {
                    let o = (b + s * stride) * m + js.start;
                    let (fr, fi) = (&full.re[o..o + w], &full.im[o..o + w]);
                    for j in 0..w {
                        yr[j] += kr[j] * fr[j] + ki[j] * fi[j];
                        yi[j] += kr[j] * fi[j] - ki[j] * fr[j];
                    }
                }
            }
        }
    }

    fn apply(&self, x: &[C], out: &mut [C], full: &mut Split, y: &mut Split, acc: &mut Split) {
        let m = self.m;
        self.expand(x, full);
        for hh in 0..self.grid.nh() {
            self.coupling_block(full, hh, y);
            let base = hh * m * m;
            let (ar, ai) = (&mut acc.re[..m], &mut acc.im[..m]);
            for i in 0..m {
                ar[i] = x[hh * m + i].re;
                ai[i] = x[hh * m + i].im;
            }
            // Column by column: every output row sums over j in order, as a row dot product.
            for j in 0..m {
                let (yr, yi) = (y.re[j], y.im[j]);
                let hr = &self.h_re[base + j * m..base + (j + 1) * m];
                let hi = &self.h_im[base + j * m..base + (j + 1) * m];
                for i in 0..m {
                    ar[i] += hr[i] * yr - hi[i] * yi;
                    ai[i] += hr[i] * yi + hi[i] * yr;
                }
            }
            for i in 0..m {
                out[hh * m + i] = C::new(ar[i], ai[i]);
            }
        }
        for v in out.iter_mut().take(m) {
            v.im = 0.0;
        }
    }

    /// y(δ) as an m × nh matrix.
    pub(super) fn coupling_cmat(&self, x: &[C], full: &mut Split) -> CMat {
        let m = self.m;
        let nh = self.grid.nh();
        self.expand(x, full);
        let mut y = Split::zeros(m);
        let mut out = CMat::zeros(m, nh);
        for hh in 0..nh {
            self.coupling_block(full, hh, &mut y);
            for j in 0..m {
                out.re[(j, hh)] = y.re[j];
                out.im[(j, hh)] = if hh == 0 { 0.0 } else { y.im[j] };
            }
        }
        out
    }
}

/// GMRES buffers and the reduced operator's scratch (the full-box coupling buffers), allocated
/// once per solve.
pub(super) struct Workspace {
    pub(super) krylov: Krylov,
    pub(super) full: Split,
    ybuf: Split,
    accbuf: Split,
}

impl Workspace {
    pub(super) fn new(len: usize, restart: usize, full_len: usize, m: usize) -> Workspace {
        Workspace {
            krylov: Krylov::new(len, restart),
            full: Split::zeros(full_len),
            ybuf: Split::zeros(m),
            accbuf: Split::zeros(m),
        }
    }

    /// Restarted GMRES on the reduced operator.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn gmres(
        &mut self,
        op: &Reduced,
        b: &[C],
        x: &mut [C],
        w: &[f64],
        tol: f64,
        restart: usize,
        max_iter: usize,
    ) -> Result<(usize, f64), (usize, f64)> {
        let Workspace {
            krylov,
            full,
            ybuf,
            accbuf,
        } = self;
        let mut apply = |v: &[C], out: &mut [C]| op.apply(v, out, full, ybuf, accbuf);
        gmres(&mut apply, b, x, w, tol, restart, max_iter, krylov)
    }
}

/// The Krylov basis, Hessenberg matrix and Givens rotations of one GMRES (allocated once).
pub(super) struct Krylov {
    basis: Vec<Vec<C>>,
    hess: Vec<f64>,
    cs: Vec<f64>,
    sn: Vec<f64>,
    g: Vec<f64>,
    yk: Vec<f64>,
}

impl Krylov {
    pub(super) fn new(len: usize, restart: usize) -> Krylov {
        Krylov {
            basis: (0..=restart).map(|_| vec![ZERO; len]).collect(),
            hess: vec![0.0; (restart + 1) * restart],
            cs: vec![0.0; restart],
            sn: vec![0.0; restart],
            g: vec![0.0; restart + 1],
            yk: vec![0.0; restart],
        }
    }
}

pub(super) fn wdot(w: &[f64], a: &[C], b: &[C]) -> f64 {
    let mut s = 0.0;
    for i in 0..a.len() {
        s += w[i] * (a[i].re * b[i].re + a[i].im * b[i].im);
    }
    s
}

/// Restarted GMRES with real coefficients in the conjugate-symmetric subspace (inner product
/// Re Σ over the whole box). Returns (iterations, relative residual) or the same on failure.
#[allow(clippy::too_many_arguments)]
pub(super) fn gmres(
    apply: &mut dyn FnMut(&[C], &mut [C]),
    b: &[C],
    x: &mut [C],
    w: &[f64],
    tol: f64,
    restart: usize,
    max_iter: usize,
    ws: &mut Krylov,
) -> Result<(usize, f64), (usize, f64)> {
    let len = b.len();
    let bnorm = wdot(w, b, b).sqrt();
    if bnorm == 0.0 {
        x.iter_mut().for_each(|v| *v = ZERO);
        return Ok((0, 0.0));
    }
    let ld = restart + 1;
    let mut iters = 0;
    loop {
        // r = b − A x
        {
            let (first, _) = ws.basis.split_at_mut(1);
            apply(x, &mut first[0]);
            for i in 0..len {
                first[0][i] = b[i] - first[0][i];
            }
        }
        let beta = wdot(w, &ws.basis[0], &ws.basis[0]).sqrt();
        let rel = beta / bnorm;
        if rel <= tol {
            return Ok((iters, rel));
        }
        if iters >= max_iter || !rel.is_finite() {
            return Err((iters, rel));
        }
        let inv = 1.0 / beta;
        ws.basis[0].iter_mut().for_each(|v| *v *= inv);
        ws.g.iter_mut().for_each(|v| *v = 0.0);
        ws.g[0] = beta;
        let mut k_used = 0;
        for k in 0..restart {
            {
                let (lo, hi) = ws.basis.split_at_mut(k + 1);
                apply(&lo[k], &mut hi[0]);
                // Modified Gram–Schmidt.
                for (i, vi) in lo.iter().enumerate() {
                    let hik = wdot(w, vi, &hi[0]);
                    for (t, s) in hi[0].iter_mut().zip(vi.iter()) {
                        *t -= s * hik;
                    }
                    ws.hess[k * ld + i] = hik;
                }
            }
            iters += 1;
            let hk1 = wdot(w, &ws.basis[k + 1], &ws.basis[k + 1]).sqrt();
            ws.hess[k * ld + k + 1] = hk1;
            if hk1 > 0.0 {
                let inv = 1.0 / hk1;
                ws.basis[k + 1].iter_mut().for_each(|v| *v *= inv);
            }
            for i in 0..k {
                let (a, bb) = (ws.hess[k * ld + i], ws.hess[k * ld + i + 1]);
                ws.hess[k * ld + i] = ws.cs[i] * a + ws.sn[i] * bb;
                ws.hess[k * ld + i + 1] = -ws.sn[i] * a + ws.cs[i] * bb;
            }
            let (a, bb) = (ws.hess[k * ld + k], ws.hess[k * ld + k + 1]);
            let r = a.hypot(bb);
            let (c, s) = if r == 0.0 {
                (1.0, 0.0)
            } else {
                (a / r, bb / r)
            };
            ws.cs[k] = c;
            ws.sn[k] = s;
            ws.hess[k * ld + k] = r;
            ws.hess[k * ld + k + 1] = 0.0;
            ws.g[k + 1] = -s * ws.g[k];
            ws.g[k] *= c;
            k_used = k + 1;
            if ws.g[k + 1].abs() <= 0.5 * tol * bnorm || iters >= max_iter || hk1 == 0.0 {
                break;
            }
        }
        // Back substitution and update.
        for i in (0..k_used).rev() {
            let mut s = ws.g[i];
            for j in (i + 1)..k_used {
                s -= ws.hess[j * ld + i] * ws.yk[j];
            }
            let d = ws.hess[i * ld + i];
            ws.yk[i] = if d != 0.0 { s / d } else { 0.0 };
        }
        for i in 0..k_used {
            let yi = ws.yk[i];
            for (xv, v) in x.iter_mut().zip(ws.basis[i].iter()) {
                *xv += v * yi;
            }
        }
    }
}
