// Joints that go round in a loop: a tree has no cycle (a closed chain is a `closure`).
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(a, mass = m), link(b, mass = m), link(c, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = a, axis = z))]
#[statics(joint(q2, revolute, parent = b, child = c, axis = z))]
#[statics(joint(q3, revolute, parent = c, child = b, axis = z))]
struct Loop {
    m: f64,
}

fn main() {}
