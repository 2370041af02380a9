//! Operator traits for ring types, all delegating to [`crate::Ring`], so that `&a + &b` and
//! `a * b` read like mathematics in user code.

/// Implements `+ - *` (by value and by reference), unary `-` and the `op=` forms for a type
/// that implements [`crate::Ring`].
#[macro_export]
macro_rules! ring_ops {
    ($t:ty) => {
        $crate::ring_ops!(@bin $t, Add, add, AddAssign, add_assign);
        $crate::ring_ops!(@bin $t, Sub, sub, SubAssign, sub_assign);
        $crate::ring_ops!(@bin $t, Mul, mul, MulAssign, mul_assign);
        impl std::ops::Neg for $t {
            type Output = $t;
            fn neg(self) -> $t {
                $crate::Ring::neg(&self)
            }
        }
        impl std::ops::Neg for &$t {
            type Output = $t;
            fn neg(self) -> $t {
                $crate::Ring::neg(self)
            }
        }
    };
    (@bin $t:ty, $tr:ident, $m:ident, $tra:ident, $ma:ident) => {
        impl std::ops::$tr<&$t> for &$t {
            type Output = $t;
            fn $m(self, rhs: &$t) -> $t {
                $crate::Ring::$m(self, rhs)
            }
        }
        impl std::ops::$tr<$t> for $t {
            type Output = $t;
            fn $m(self, rhs: $t) -> $t {
                $crate::Ring::$m(&self, &rhs)
            }
        }
        impl std::ops::$tr<&$t> for $t {
            type Output = $t;
            fn $m(self, rhs: &$t) -> $t {
                $crate::Ring::$m(&self, rhs)
            }
        }
        impl std::ops::$tra<&$t> for $t {
            fn $ma(&mut self, rhs: &$t) {
                *self = $crate::Ring::$m(&*self, rhs);
            }
        }
        impl std::ops::$tra<$t> for $t {
            fn $ma(&mut self, rhs: $t) {
                *self = $crate::Ring::$m(&*self, &rhs);
            }
        }
    };
}

/// Serializes a number as its decimal string (exact, and readable by any JSON consumer) and
/// reads it back with `FromStr`.
#[macro_export]
macro_rules! serde_via_string {
    ($t:ty) => {
        impl serde::Serialize for $t {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(&self.to_string())
            }
        }
        impl<'de> serde::Deserialize<'de> for $t {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let s = <String as serde::Deserialize>::deserialize(d)?;
                s.parse().map_err(serde::de::Error::custom)
            }
        }
    };
}
