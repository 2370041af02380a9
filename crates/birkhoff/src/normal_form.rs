//! The engine's one normal-form type: `H = H2 + H4(I) + ... + H_2N(I)` in the actions, for any
//! coefficient ring and any number of degrees of freedom, with its convention carried as data
//! (signed frequencies and action names) so that every consumer reads it the same way.

use kamnf_poly::{Error, Gauss, MPoly, Param, Rat, Ring, Vars};
use std::sync::Arc;

/// A Birkhoff normal form through `H_{2N}`.
///
/// Convention: `H2 = sum_j omega[j] I_j` with signed frequencies `omega[j]` (a negative one is
/// an oscillator of negative Krein signature), `I_j = (Q_j^2 + P_j^2)/2` in the normalising
/// coordinates, and `h[k]` homogeneous of degree k in the actions. The paper's
/// `H2 = omega1 w1 - omega2 w2` (omega1, omega2 > 0) is `omega = [omega1, -omega2]` with actions
/// named w1, w2.
#[derive(Clone, Debug)]
pub struct NormalForm<R> {
    /// N: the normal form runs through H_{2N}.
    pub order: u32,
    /// The signed frequencies, one per degree of freedom.
    pub omega: Vec<R>,
    /// The action variables, one per degree of freedom, in the order of `omega`.
    pub actions: Arc<Vars>,
    /// `h[k]` = H_{2k} in the actions, k = 0..=N (`h[0] = 0`, `h[1] = H2`).
    pub h: Vec<MPoly<R>>,
    /// The generating functions of the normalising transformation, as the route made them.
    pub generators: Generators<R>,
}

/// The generating functions of a normal form, in the coordinates of the route that made them.
#[derive(Clone, Debug)]
pub enum Generators<R> {
    /// Not computed.
    None,
    /// The paper's invariant route: the generating function of step k in the SO(2)
    /// invariants (w1, w2, v3, v4), entry k for k = 0..=N (entries 0 and 1 zero).
    Invariants(Vec<MPoly<R>>),
    /// The complex Birkhoff route: `g[d]` of degree d = 3..=2N in `x_j = q_j + i p_j`,
    /// `y_j = q_j - i p_j` (variables x1, y1, x2, y2, ...), entries 0..=2 zero. The normal
    /// form is `exp(ad g[2N]) ... exp(ad g[3]) H` with `ad G = {G, .}` and
    /// `{F, G} = sum_j dF/dp_j dG/dq_j - dF/dq_j dG/dp_j`.
    Complex(Vec<MPoly<Gauss>>),
}

impl NormalForm<Param> {
    /// The exact normal form at a rational point of the parameter space.
    pub fn at(&self, point: &[Rat]) -> Result<NormalForm<Rat>, Error> {
        self.try_map(|c| c.eval(point))
    }

    /// The normal form in floating point at a point of the parameter space.
    pub fn at_f64(&self, point: &[f64]) -> Result<NormalForm<f64>, Error> {
        self.try_map(|c| c.eval_f64(point))
    }
}

impl<R: Ring> NormalForm<R> {
    /// The number of degrees of freedom.
    pub fn degrees_of_freedom(&self) -> usize {
        self.omega.len()
    }

    /// `H2 + H4 + ... + H_{2k}` (the truncated normal form `H^nf_{2k}`).
    pub fn truncated(&self, k: usize) -> MPoly<R> {
        self.h[..=k.min(self.order as usize)]
            .iter()
            .fold(MPoly::zero(&self.actions), |a, p| &a + p)
    }

    /// The generating functions of the invariant route (empty for any other route).
    pub fn invariant_generators(&self) -> &[MPoly<R>] {
        match &self.generators {
            Generators::Invariants(g) => g,
            _ => &[],
        }
    }

    /// The generating functions of the complex Birkhoff route (empty for any other route).
    pub fn complex_generators(&self) -> &[MPoly<Gauss>] {
        match &self.generators {
            Generators::Complex(g) => g,
            _ => &[],
        }
    }

    /// The same normal form with every coefficient mapped by `f` (evaluation at a point,
    /// conversion to floating point); complex-route generators, exact data over Q(i), are kept.
    pub fn try_map<T: Ring>(
        &self,
        f: impl Fn(&R) -> Result<T, Error>,
    ) -> Result<NormalForm<T>, Error> {
        let map = |p: &MPoly<R>| -> Result<MPoly<T>, Error> {
            let t: Vec<(Vec<u32>, T)> = p
                .terms()
                .map(|(e, c)| Ok((e, f(c)?)))
                .collect::<Result<_, Error>>()?;
            MPoly::from_terms(p.vars(), t)
        };
        Ok(NormalForm {
            order: self.order,
            omega: self.omega.iter().map(&f).collect::<Result<_, _>>()?,
            actions: self.actions.clone(),
            h: self.h.iter().map(map).collect::<Result<_, _>>()?,
            generators: match &self.generators {
                Generators::None => Generators::None,
                Generators::Invariants(g) => {
                    Generators::Invariants(g.iter().map(map).collect::<Result<_, _>>()?)
                }
                Generators::Complex(g) => Generators::Complex(g.clone()),
            },
        })
    }
}
