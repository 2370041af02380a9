//! Shared by the integration tests: the reference integrator.

/// Classical RK4 with n steps of `f` over time t: the reference integrator.
pub fn rk4<const N: usize>(
    f: &dyn Fn([f64; N]) -> [f64; N],
    x: [f64; N],
    t: f64,
    n: usize,
) -> [f64; N] {
    let h = t / n as f64;
    let add =
        |a: [f64; N], b: [f64; N], s: f64| -> [f64; N] { std::array::from_fn(|i| a[i] + s * b[i]) };
    let mut x = x;
    for _ in 0..n {
        let k1 = f(x);
        let k2 = f(add(x, k1, h / 2.0));
        let k3 = f(add(x, k2, h / 2.0));
        let k4 = f(add(x, k3, h));
        x = std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
    }
    x
}
