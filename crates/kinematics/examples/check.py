"""Recomputes the lesson's numbers for the one-metre arm, rates held constant.

Standard library only: the same calculation as check.rs, line for line.
"""

import math

L1 = L2 = 1.0  # link lengths in metres


def tip(q1, q2):
    """Forward kinematics: the tip position for joint angles in radians."""
    return (L1 * math.cos(q1) + L2 * math.cos(q1 + q2),
            L1 * math.sin(q1) + L2 * math.sin(q1 + q2))


def jacobian(q1, q2):
    """Rows are the outputs x, y; columns the inputs q1, q2 (m/rad)."""
    s1, c1 = math.sin(q1), math.cos(q1)
    s12, c12 = math.sin(q1 + q2), math.cos(q1 + q2)
    return ((-L1 * s1 - L2 * s12, -L2 * s12),
            (L1 * c1 + L2 * c12, L2 * c12))


def velocity(q1, q2, rate1, rate2):
    """Tip velocity J(q) q-dot, in m/s."""
    (a, b), (c, d) = jacobian(q1, q2)
    return (a * rate1 + b * rate2, c * rate1 + d * rate2)


def finite_step(q1, q2, rate1, rate2, dt):
    """Exact tip after dt seconds, and its distance from the linear prediction."""
    x, y = tip(q1, q2)
    vx, vy = velocity(q1, q2, rate1, rate2)
    linear = (x + vx * dt, y + vy * dt)
    exact = tip(q1 + rate1 * dt, q2 + rate2 * dt)
    error = math.hypot(exact[0] - linear[0], exact[1] - linear[1])
    return exact, error


def fixed(value):
    # A value that rounds to zero must not print as -0.000000.
    if abs(value) < 5e-7:
        value = 0.0
    return f"{value:.6f}"


def pair(p):
    return f"({fixed(p[0])}, {fixed(p[1])})"


q = (math.radians(0.0), math.radians(90.0))
rates = (0.5, -0.5)
print(f"Initial tip: {pair(tip(*q))}")
print(f"Tip velocity: {pair(velocity(*q, *rates))}")
for dt, label in ((0.2, "0.2"), (0.1, "0.1"), (0.0, "0.0")):
    exact, error = finite_step(*q, *rates, dt)
    print(f"dt={label}: exact={pair(exact)}, error={fixed(error)}")

# Straight arm, with rates from the null space of J(0, 0).
straight = (0.0, 0.0)
null_rates = (0.5, -1.0)
print(f"Null initial velocity: {pair(velocity(*straight, *null_rates))}")
exact, _ = finite_step(*straight, *null_rates, 0.2)
print(f"Null finite-step tip: {pair(exact)}")
