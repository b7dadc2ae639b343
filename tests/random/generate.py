#!/usr/bin/env python3
"""Writes `tests/random/robots.rs`: random robots through the generated code (issue 17).

    python3 tests/random/generate.py          # rewrites tests/random/robots.rs
    python3 tests/random/generate.py --stats  # also prints the feature mix

(`--count N`, `--seed S` and `--heavy` write other robots, for exploration; the checked-in file
is the one written without them.)

Deterministic (a fixed seed and its own SplitMix64, no dependencies). For every robot it
writes:

- a `#[derive(ConstrainedStatics)]` struct: a tree of 1-7 moving joints (revolute and
  prismatic) plus fixed joints, named and vector axes, random `xyz`/`rpy` offsets and joint
  limits, masses and centres of mass (numbers, or expressions of struct fields, which are
  run-time parameters), extra frames, wrench sites, springs of the three kinds and constraints
  of every kind of the grammar; about one robot in five is generic over its scalar;
- the same robot built with `statics_reference::RefRobot::builder`, its values computed in Rust
  from the same struct fields;
- the expected constraint rows: each row's `φ` and contact normal from the REFERENCE's frame
  poses with the kind's formula (the helpers `plane`, `sphere`, ... of
  `tests/random_robots.rs`); a general surface's gradient is differentiated here, in Python;
- the names of the constraint rows, which are unilateral, and the joint limits.

Robots are checked here before they are written (with a small forward kinematics of its own):
frames joined by a distance, a spring with a rest length or a constant-force spring stay apart,
a contact point stays off a sphere's centre and a cylinder's axis, and a general surface's
gradient stays away from zero, on many random configurations, so that the test never evaluates
a formula where it is singular; a tree with a frame whose origin stays on a moving joint's axis
is redrawn (see `gen_robot`).

Size: the test's build is dominated by the generated code, which grows fast with the number of
joints, so most robots are small (weights `MOVING_WEIGHTS`) and the large ones sparser (`LARGE`);
`cargo test --test random_robots` builds and runs in about 1.5 minutes on a quiet 2-core machine.
"""

import math
import os
import re
import sys

SEED = 0x5EED_0017
COUNT = 320
# Moving joints per robot: weights of 1, 2, ..., 7 (small robots keep the test's build short).
MOVING_WEIGHTS = [28, 26, 20, 10, 6, 5, 5]
# From this many moving joints on, robots are sparser (more named axes, fewer turned joints,
# frames, springs and constraints): their generated code grows fast with the depth of the tree.
LARGE = 4
# Configurations drawn here to keep robots away from singular formulas.
VALIDATION_CONFIGS = 150
# Smallest distance / radial distance / gradient norm accepted on those configurations.
MARGIN = 0.05

MASK = (1 << 64) - 1


class SplitMix64:
    """The generator of `statics_reference::SplitMix64`, in Python."""

    def __init__(self, seed):
        self.state = seed & MASK

    def next_u64(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return z ^ (z >> 31)

    def next_f64(self):
        return (self.next_u64() >> 11) / float(1 << 53)

    def uniform(self, lo, hi):
        return lo + (hi - lo) * self.next_f64()

    def below(self, n):
        return self.next_u64() % n

    def chance(self, p):
        return self.next_f64() < p

    def pick(self, items):
        return items[self.below(len(items))]

    def weighted(self, weights):
        total = sum(weights)
        r = self.next_f64() * total
        for i, w in enumerate(weights):
            if r < w:
                return i
            r -= w
        return len(weights) - 1

    def shuffle(self, items):
        for k in range(len(items) - 1, 0, -1):
            j = self.below(k + 1)
            items[k], items[j] = items[j], items[k]


# ---------------------------------------------------------------------------------------------
# Expressions: tuples ('num', v), ('par', k), ('coord', i), ('fpos', frame, axis), ('pt', axis),
# ('neg', a), ('add' | 'sub' | 'mul' | 'div', a, b), ('sin' | 'cos' | 'sqrt', a), ('powi', a, n).


def num(v):
    return ('num', float(v))


def rnd(v, digits=4):
    """A number rounded for readable source (never -0.0)."""
    v = round(v, digits)
    return 0.0 if v == 0 else v


def lit(v):
    s = repr(float(v))
    assert 'inf' not in s and 'nan' not in s, s
    return s


AXES = ['x', 'y', 'z']
BINARY = {'add': ' + ', 'sub': ' - ', 'mul': ' * ', 'div': ' / '}
# Precedence for printing: sums 1, products 2, unary minus 3, atoms 4.
PREC = {'add': 1, 'sub': 1, 'mul': 2, 'div': 2, 'neg': 3}


def evaluate(e, env):
    t = e[0]
    if t == 'num':
        return e[1]
    if t == 'par':
        return env['params'][e[1]]
    if t == 'coord':
        return env['q'][e[1]]
    if t == 'fpos':
        return env['fpos'](e[1])[e[2]]
    if t == 'pt':
        return env['pt'][e[1]]
    if t == 'neg':
        return -evaluate(e[1], env)
    if t in BINARY:
        a, b = evaluate(e[1], env), evaluate(e[2], env)
        return {'add': a + b, 'sub': a - b, 'mul': a * b, 'div': a / b if b != 0 else math.inf}[t]
    if t == 'sin':
        return math.sin(evaluate(e[1], env))
    if t == 'cos':
        return math.cos(evaluate(e[1], env))
    if t == 'sqrt':
        return math.sqrt(evaluate(e[1], env))
    if t == 'powi':
        return evaluate(e[1], env) ** e[2]
    raise ValueError(e)


def prec(e):
    return PREC.get(e[0], 4)


def render(e, style, names):
    """`style` 'attr' (the derive's grammar) or 'rust' (the test's code); `names` maps
    parameters, coordinates, frame coordinates and surface points to text."""

    def go(e, need):
        t = e[0]
        if t == 'num':
            s = lit(e[1]) + ('_f64' if style == 'rust' else '')
            if e[1] < 0 and need > 0:
                return '(' + s + ')'
            return s
        if t == 'par':
            return names['par'](e[1])
        if t == 'coord':
            return names['coord'](e[1])
        if t == 'fpos':
            return names['fpos'](e[1], e[2])
        if t == 'pt':
            return names['pt'](e[1])
        if t == 'neg':
            s = '-' + go(e[1], 3)
            return '(' + s + ')' if need >= 3 else s
        if t in BINARY:
            p = PREC[t]
            # Left operand at the same level, right one tighter (a - (b - c), a / (b * c)).
            s = go(e[1], p) + BINARY[t] + go(e[2], p + 1)
            return '(' + s + ')' if need > p else s
        if t in ('sin', 'cos', 'sqrt'):
            if style == 'attr':
                return '%s(%s)' % (t, go(e[1], 0))
            return '%s.%s()' % (go(e[1], 4), t)
        if t == 'powi':
            if style == 'attr':
                return 'powi(%s, %d)' % (go(e[1], 0), e[2])
            return '%s.powi(%d)' % (go(e[1], 4), e[2])
        raise ValueError(e)

    return go(e, 0)


def attr(e):
    return render(e, 'attr', ATTR_NAMES)


ATTR_NAMES = {
    'par': lambda k: 'p%d' % k,
    'coord': None,  # set per robot
    'fpos': lambda f, k: '%s.%s' % (f, AXES[k]),
    'pt': lambda k: AXES[k],
}


def zero(e):
    return e[0] == 'num' and e[1] == 0.0


def s_add(a, b):
    if zero(a):
        return b
    if zero(b):
        return a
    return ('add', a, b)


def s_sub(a, b):
    if zero(b):
        return a
    if zero(a):
        return s_neg(b)
    return ('sub', a, b)


def s_neg(a):
    if zero(a):
        return a
    if a[0] == 'num':
        return num(-a[1])
    return ('neg', a)


def s_mul(a, b):
    if zero(a) or zero(b):
        return num(0.0)
    if a == num(1.0):
        return b
    if b == num(1.0):
        return a
    return ('mul', a, b)


def s_div(a, b):
    if zero(a):
        return a
    return ('div', a, b)


def diff(e, k):
    """d e / d(point coordinate k), for the gradient of a surface."""
    t = e[0]
    if t in ('num', 'par'):
        return num(0.0)
    if t == 'pt':
        return num(1.0 if e[1] == k else 0.0)
    if t in ('coord', 'fpos'):
        raise ValueError('not in a surface: %r' % (e,))
    if t == 'neg':
        return s_neg(diff(e[1], k))
    a, da = e[1], diff(e[1], k)
    if t == 'add':
        return s_add(da, diff(e[2], k))
    if t == 'sub':
        return s_sub(da, diff(e[2], k))
    if t == 'mul':
        return s_add(s_mul(da, e[2]), s_mul(a, diff(e[2], k)))
    if t == 'div':
        b, db = e[2], diff(e[2], k)
        return s_sub(s_div(da, b), s_div(s_mul(a, db), ('mul', b, b)))
    if t == 'sin':
        return s_mul(('cos', a), da)
    if t == 'cos':
        return s_mul(s_neg(('sin', a)), da)
    if t == 'sqrt':
        return s_div(da, ('mul', num(2.0), e))
    if t == 'powi':
        n = e[2]
        inner = a if n == 2 else ('powi', a, n - 1)
        return s_mul(s_mul(num(float(n)), inner), da)
    raise ValueError(e)


# ---------------------------------------------------------------------------------------------
# A little forward kinematics, to keep robots away from singular formulas.


def matmul(a, b):
    return [[sum(a[i][l] * b[l][j] for l in range(3)) for j in range(3)] for i in range(3)]


def matvec(a, v):
    return [sum(a[i][l] * v[l] for l in range(3)) for i in range(3)]


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rz = [[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]]
    ry = [[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]]
    rx = [[1, 0, 0], [0, cr, -sr], [0, sr, cr]]
    return matmul(rz, matmul(ry, rx))


def axis_angle(a, th):
    x, y, z = a
    c, s = math.cos(th), math.sin(th)
    v = 1 - c
    return [[c + x * x * v, x * y * v - z * s, x * z * v + y * s],
            [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
            [z * x * v - y * s, z * y * v + x * s, c + z * z * v]]


def compose(p1, p2):
    (r1, t1), (r2, t2) = p1, p2
    return (matmul(r1, r2), [a + b for a, b in zip(matvec(r1, t2), t1)])


def norm(v):
    return math.sqrt(sum(x * x for x in v))


def sub3(a, b):
    return [x - y for x, y in zip(a, b)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


# ---------------------------------------------------------------------------------------------
# Robots.


class Robot:
    def __init__(self, index, rng):
        self.index = index
        self.rng = rng
        self.name = 'R%03d' % index
        self.params = []  # values of the struct fields p0, p1, ...
        self.generic = False
        self.links = []  # dicts: name, mass (expr or None), com (list of 3 exprs or None)
        self.joints = []  # dicts: name, kind, parent, child, axis, xyz, rpy, limits
        self.frames = []  # dicts: name, link, xyz, rpy
        self.gravity = None
        self.wrenches = []
        self.springs = []
        self.constraints = []  # items: dicts with 'kind' and the data of each kind
        self.coords = []  # joint names of the coordinates, in q order
        self.large = False  # a sparser robot (see LARGE)

    # -- values ----------------------------------------------------------------------------
    def param(self, v):
        self.params.append(rnd(v, 5))
        return len(self.params) - 1

    def value(self, v, positive=False, p=0.35):
        """`v` as a number, or (with probability `p`) through a struct field, in one of a few
        shapes; the number the expression evaluates to may differ slightly from `v`."""
        rng = self.rng
        v = rnd(v)
        if not rng.chance(p):
            return num(v)
        shape = rng.below(9)
        if shape == 0 or (positive and shape == 5 and v <= 0):
            return ('par', self.param(v))
        if shape == 1:
            return ('mul', num(2.0), ('par', self.param(v / 2)))
        if shape == 2:
            return ('div', ('par', self.param(v * 2)), num(2.0))
        if shape == 3 and not positive:
            return ('neg', ('par', self.param(-v)))
        if shape == 4:
            c = rnd(rng.uniform(-0.5, 0.5), 2)
            if positive:
                c = abs(c)
                return ('add', ('par', self.param(max(v - c, 0.0))), num(c))
            return ('add', ('par', self.param(v - c)), num(c))
        if shape == 5:
            return ('powi', ('par', self.param(math.sqrt(v))), 2) if positive else ('par', self.param(v))
        if shape == 6 and self.params:
            # Reuse a parameter (one length in several places).
            k = rng.below(len(self.params))
            pk = self.params[k]
            if abs(pk) > 0.05:
                c = rnd(v / pk, 4)
                if not positive or c > 0:
                    return ('mul', ('par', k), num(c))
        if shape == 7 and positive:
            return ('sqrt', ('par', self.param(v * v)))
        if shape == 8 and abs(v) < 0.95:
            if rng.chance(0.5):
                return ('sin', ('par', self.param(math.asin(v))))
            if v > 0 or not positive:
                return ('cos', ('par', self.param(math.acos(v))))
        return ('par', self.param(v))

    def vec(self, scale, zeros=0.3, p=0.3):
        rng = self.rng
        return [num(0.0) if rng.chance(zeros) else self.value(rng.uniform(-scale, scale), p=p)
                for _ in range(3)]

    def rpy(self):
        rng = self.rng
        k = rng.below(20)
        if k < 7 or (self.large and k < 12):
            return None
        if k < 10:
            turns = [0.0, math.pi / 2, -math.pi / 2, math.pi]
            return [num(rng.pick(turns)) for _ in range(3)]
        if k < 17:
            return [num(rnd(rng.uniform(-math.pi, math.pi))) for _ in range(3)]
        return [('par', self.param(rng.uniform(-math.pi, math.pi))) if rng.chance(0.6)
                else num(rnd(rng.uniform(-1, 1))) for _ in range(3)]

    def ev(self, e, **env):
        env['params'] = self.params
        return evaluate(e, env)

    def ev3(self, v):
        return [0.0, 0.0, 0.0] if v is None else [self.ev(x) for x in v]

    # -- names -----------------------------------------------------------------------------
    def frame_names(self):
        return [l['name'] for l in self.links] + [f['name'] for f in self.frames]

    def moving_frames(self):
        """Frames whose position depends on q (a moving joint between them and the root)."""
        moving_links = set()
        by_child = {j['child']: j for j in self.joints}
        for l in self.links:
            n = l['name']
            while n in by_child:
                j = by_child[n]
                if j['kind'] != 'fixed':
                    moving_links.add(l['name'])
                    break
                n = j['parent']
        out = [l['name'] for l in self.links if l['name'] in moving_links]
        out += [f['name'] for f in self.frames if f['link'] in moving_links]
        return out

    # -- kinematics ------------------------------------------------------------------------
    def random_q(self, rng):
        q = []
        for name in self.coords:
            j = self.joint(name)
            if j['limits'] is not None:
                q.append(rng.uniform(*j['limits']))
            elif j['kind'] == 'prismatic':
                q.append(rng.uniform(-0.5, 0.5))
            else:
                q.append(rng.uniform(-math.pi, math.pi))
        return q

    def joint(self, name):
        return next(j for j in self.joints if j['name'] == name)

    def poses(self, q):
        """World pose (R, t) of every link and frame by name."""
        values = dict(zip(self.coords, q))
        poses = {self.links_by_order[0]: ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [0.0, 0.0, 0.0])}
        for j in self.joints:  # parents come first (pre-order)
            xyz = self.ev3(j['xyz'])
            rpy = self.ev3(j['rpy'])
            pose = compose(poses[j['parent']], (rpy_matrix(*rpy), xyz))
            if j['kind'] == 'revolute':
                pose = compose(pose, (axis_angle(unit(j['axis_vec']), values[j['name']]), [0, 0, 0]))
            elif j['kind'] == 'prismatic':
                a = unit(j['axis_vec'])
                pose = compose(pose, ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [x * values[j['name']] for x in a]))
            poses[j['child']] = pose
        for f in self.frames:
            poses[f['name']] = compose(poses[f['link']], (rpy_matrix(*self.ev3(f['rpy'])), self.ev3(f['xyz'])))
        return poses


def unit(v):
    n = norm(v)
    return [x / n for x in v]


def named_axis(a):
    return ('named', a)


def axis_vector(axis):
    if axis[0] == 'named':
        s = axis[1]
        sign = -1.0 if s.startswith('-') else 1.0
        v = [0.0, 0.0, 0.0]
        v[AXES.index(s[-1])] = sign
        return v
    return axis[1]


def gen_tree(r):
    rng = r.rng
    n_move = 1 + rng.weighted(MOVING_WEIGHTS)
    r.large = n_move >= LARGE
    n_fixed = rng.weighted([70, 25, 5] if r.large else [50, 35, 15])
    kinds = ['revolute' if rng.chance(0.7) else 'prismatic' for _ in range(n_move)]
    for _ in range(n_fixed):
        kinds.insert(rng.below(len(kinds) + 1), 'fixed')
    n = len(kinds)
    # Link c (1..n) hangs from a link before it, often the previous one.
    parent = [None] + [c - 1 if rng.chance(0.6) else rng.below(c) for c in range(1, n + 1)]
    children = {i: [c for c in range(1, n + 1) if parent[c] == i] for i in range(n + 1)}
    order = []

    def visit(i):
        order.append(i)
        for c in children[i]:
            visit(c)

    visit(0)
    # Relabel links in pre-order: joint k (declaration order) has child link l{k+1}, which is the
    # coordinate order of the derive (declaration) and of the reference (depth-first).
    new = {old: k for k, old in enumerate(order)}
    link_names = ['l%d' % k for k in range(n + 1)]
    r.links_by_order = link_names
    for k in range(n + 1):
        mass = None
        if k > 0 or rng.chance(0.2):
            m = rng.below(10)
            if m == 0:
                mass = num(0.0)
            elif m > 1:
                mass = r.value(rng.uniform(0.1, 4.0), positive=True, p=0.4)
        com = None if rng.chance(0.2) else r.vec(0.4, zeros=0.3)
        r.links.append({'name': link_names[k], 'mass': mass, 'com': com})
    prev_axis = {}
    for k in range(n):
        child_old = order[k + 1]
        kind = kinds[child_old - 1]
        parent_name = link_names[new[parent[child_old]]]
        name = 'j%d' % k
        axis = None
        if kind != 'fixed':
            c = rng.below(20)
            if c < (8 if r.large else 4) and parent_name in prev_axis:
                axis = prev_axis[parent_name]
            elif c < (17 if r.large else 12):
                axis = named_axis(('-' if rng.chance(0.4) else '') + rng.pick(AXES))
            else:
                while True:
                    v = [rnd(rng.uniform(-1.5, 1.5), 2) if rng.chance(0.8) else 0.0 for _ in range(3)]
                    if norm(v) > 0.3:
                        break
                axis = ('vec', v)
            prev_axis[link_names[k + 1]] = axis
        limits = None
        if kind == 'revolute' and rng.chance(0.3):
            limits = (rnd(rng.uniform(-2.8, -0.3), 3), rnd(rng.uniform(0.3, 2.8), 3))
        elif kind == 'prismatic' and rng.chance(0.4):
            limits = (rnd(rng.uniform(-0.6, -0.05), 3), rnd(rng.uniform(0.05, 0.8), 3))
        effort = rnd(rng.uniform(5, 100), 1) if kind != 'fixed' and rng.chance(0.15) else None
        xyz = None if rng.chance(0.1) else r.vec(0.6, zeros=0.35)
        joint = {'name': name, 'kind': kind, 'parent': parent_name, 'child': link_names[k + 1],
                 'axis': axis, 'axis_vec': axis_vector(axis) if axis else None,
                 'xyz': xyz, 'rpy': r.rpy(), 'limits': limits, 'effort': effort}
        r.joints.append(joint)
        if kind != 'fixed':
            r.coords.append(name)
    for k in range(rng.weighted([50, 35, 15] if r.large else [25, 35, 25, 15])):
        r.frames.append({'name': 'f%d' % k, 'link': rng.pick(link_names),
                         'xyz': r.vec(0.5, zeros=0.2), 'rpy': r.rpy()})
    if rng.chance(0.6):
        g = [rnd(rng.uniform(-10, 10), 3) for _ in range(3)]
        r.gravity = [r.value(x, p=0.3) for x in g]
    names = r.frame_names()
    for _ in range(rng.weighted([30, 35, 25, 10])):
        f = rng.pick(names)
        if f not in r.wrenches:
            r.wrenches.append(f)


def coord_name(r):
    return lambda i: r.coords[i]


def gen_springs(r, samples):
    rng = r.rng
    names = r.frame_names()
    moving = r.moving_frames()
    for k in range(rng.weighted([50, 35, 15] if r.large else [35, 30, 22, 13])):
        kind = rng.weighted([35, 25, 20, 20])
        name = 's%d' % k
        if kind == 0:
            j = rng.pick(r.coords)
            rest = rnd(rng.uniform(-1.0, 1.0), 3)
            r.springs.append({'kind': 'joint', 'name': name, 'joint': j,
                              'stiffness': r.value(rng.uniform(0.5, 30.0), positive=True),
                              'rest': r.value(rest)})
            continue
        for _ in range(10):
            a, b = rng.pick(moving), rng.pick(names)
            if a == b:
                continue
            if kind == 1:
                r.springs.append({'kind': 'frames', 'name': name, 'a': a, 'b': b,
                                  'stiffness': r.value(rng.uniform(1.0, 60.0), positive=True),
                                  'rest_length': num(0.0)})
                break
            if min_distance(r, samples, a, b) < MARGIN:
                continue
            if kind == 2:
                r.springs.append({'kind': 'frames', 'name': name, 'a': a, 'b': b,
                                  'stiffness': r.value(rng.uniform(1.0, 60.0), positive=True),
                                  'rest_length': r.value(rng.uniform(0.05, 0.8), positive=True)})
            else:
                r.springs.append({'kind': 'force', 'name': name, 'a': a, 'b': b,
                                  'force': r.value(rng.uniform(-40.0, 40.0))})
            break


def min_distance(r, samples, a, b):
    return min(norm(sub3(s[a][1], s[b][1])) for s in samples)


def position(samples, f):
    return [s[f][1] for s in samples]


def gen_constraints(r, samples):
    """Constraint items; `samples` are the poses at the validation configurations."""
    rng = r.rng
    names = r.frame_names()
    moving = r.moving_frames()
    rows = 0
    count = rng.weighted([25, 45, 30] if r.large else [12, 30, 28, 18, 12])
    k = 0
    tries = 0
    while k < count and tries < 40 and rows < 7:
        tries += 1
        kind = rng.pick(['plain', 'plain', 'plane', 'sphere', 'cylinder', 'surface', 'closure',
                         'distance', 'coupling'])
        saved = len(r.params)
        item = make_constraint(r, kind, 'c%d' % k, names, moving, samples)
        if item is None or rows + len(item_rows(item)) > 8:
            del r.params[saved:]  # the fields of a rejected item
            continue
        n_rows = len(item_rows(item))
        rows += n_rows
        r.constraints.append(item)
        k += 1


def make_constraint(r, kind, name, names, moving, samples):
    rng = r.rng
    if kind == 'plain':
        terms = []
        for _ in range(1 + rng.below(3)):
            c = r.value(rnd(rng.uniform(-2.0, 2.0), 3), p=0.25)
            t = rng.below(6)
            f, ax = rng.pick(moving), rng.below(3)
            jq = ('coord', rng.below(len(r.coords)))
            if t == 0:
                term = ('fpos', f, ax)
            elif t == 1:
                term = jq
            elif t == 2:
                term = ('mul', ('fpos', f, ax), ('fpos', rng.pick(names), rng.below(3)))
            elif t == 3:
                term = ('powi', ('fpos', f, ax), 2)
            elif t == 4:
                term = (rng.pick(['sin', 'cos']), jq)
            else:
                term = ('mul', ('fpos', f, ax), jq)
            terms.append(('mul', c, term))
        e = terms[0]
        for t in terms[1:]:
            e = ('add', e, t) if rng.chance(0.6) else ('sub', e, t)
        e = ('sub', e, r.value(rnd(rng.uniform(-1, 1), 3)))
        return {'kind': 'plain', 'name': name, 'expr': e}
    if kind in ('plane', 'sphere', 'cylinder', 'surface'):
        f = rng.pick(moving)
        item = {'kind': kind, 'name': name, 'frame': f, 'bilateral': rng.chance(0.3), 'inside': False}
        pts = position(samples, f)
        p0 = rng.pick(pts)
        if kind == 'plane':
            nv = [rnd(rng.uniform(-1, 1), 2) for _ in range(3)]
            if norm(nv) < 0.3:
                return None
            n_expr = [r.value(x, p=0.2) for x in nv]
            nv = [r.ev(x) for x in n_expr]
            if norm(nv) < 0.3:
                return None
            item['normal'] = n_expr
            d = rnd(dot(unit(nv), p0) + rng.uniform(-0.2, 0.2), 3)
            item['offset'] = None if rng.chance(0.2) else r.value(d)
            return item
        if kind == 'sphere':
            c = [rnd(x + rng.uniform(-0.6, 0.6), 3) for x in p0]
            if min(norm(sub3(p, c)) for p in pts) < MARGIN:
                return None
            item['center'] = [r.value(x, p=0.25) for x in c]
            cv = [r.ev(x) for x in item['center']]
            if min(norm(sub3(p, cv)) for p in pts) < MARGIN:
                return None
            item['radius'] = r.value(rng.uniform(0.1, 0.8), positive=True)
            item['inside'] = rng.chance(0.4)
            return item
        if kind == 'cylinder':
            a = [rnd(rng.uniform(-1, 1), 2) for _ in range(3)]
            if norm(a) < 0.3:
                return None
            o = [rnd(x + rng.uniform(-0.6, 0.6), 3) for x in p0]
            item['axis'] = [r.value(x, p=0.15) for x in a]
            av = [r.ev(x) for x in item['axis']]
            if norm(av) < 0.3:
                return None
            through = rng.chance(0.8)
            item['through'] = [r.value(x, p=0.25) for x in o] if through else None
            ov = [r.ev(x) for x in item['through']] if through else [0.0, 0.0, 0.0]
            au = unit(av)

            def perp(p):
                v = sub3(p, ov)
                return norm(sub3(v, [dot(v, au) * x for x in au]))

            if min(perp(p) for p in pts) < MARGIN:
                return None
            item['radius'] = r.value(rng.uniform(0.1, 0.8), positive=True)
            item['inside'] = rng.chance(0.4)
            return item
        psi = random_surface(r, p0)
        grad = [diff(psi, k) for k in range(3)]
        for p in pts:
            g = [r.ev(gk, pt=p) for gk in grad]
            if not norm(g) >= 0.1:
                return None
        item['psi'] = psi
        item['grad'] = grad
        return item
    if kind == 'closure':
        a = rng.pick(moving)
        b = rng.pick(names)
        if a == b:
            return None
        axes = [x for x in AXES if rng.chance(0.55)]
        rng.shuffle(axes)
        align = [x for x in AXES if rng.chance(0.35)]
        rng.shuffle(align)
        omit_axes = len(axes) == 3 and rng.chance(0.5)
        if omit_axes:
            axes = list(AXES)  # the default, in its order
        if not axes and not align:
            return None
        return {'kind': 'closure', 'name': name, 'a': a, 'b': b, 'axes': axes, 'align': align,
                'omit_axes': omit_axes}
    if kind == 'distance':
        a = rng.pick(moving)
        b = rng.pick(names)
        if a == b or min_distance(r, samples, a, b) < MARGIN:
            return None
        d = rnd(norm(sub3(rng.pick(samples)[a][1], rng.pick(samples)[b][1])), 3)
        return {'kind': 'distance', 'name': name, 'a': a, 'b': b,
                'length': r.value(max(d, 0.01), positive=True)}
    # coupling
    if len(r.coords) < 2:
        return None
    i, j = rng.below(len(r.coords)), rng.below(len(r.coords))
    if i == j:
        return None
    ratio = None if rng.chance(0.25) else r.value(rnd(rng.uniform(-2, 2), 3))
    offset = None if rng.chance(0.3) else r.value(rnd(rng.uniform(-0.5, 0.5), 3))
    return {'kind': 'coupling', 'name': name, 'joint': i, 'source': j, 'ratio': ratio, 'offset': offset}


def random_surface(r, p0):
    """ψ(x, y, z), positive on the robot's side, through a region the frame visits."""
    rng = r.rng
    pt = [('pt', k) for k in range(3)]
    family = rng.below(4)
    if family == 0:
        # A quadric about a centre near the frame: ellipsoid or hyperboloid, from either side.
        c = [r.value(rnd(x + rng.uniform(-0.5, 0.5), 3), p=0.2) for x in p0]
        e = None
        for k in range(3):
            a = r.value(rnd(rng.uniform(0.3, 2.0) * (1 if rng.chance(0.8) else -1), 3), p=0.2)
            d = ('sub', pt[k], c[k])
            sq = ('powi', d, 2) if rng.chance(0.5) else ('mul', d, d)
            t = ('mul', a, sq)
            e = t if e is None else ('add', e, t)
        e = ('sub', e, r.value(rng.uniform(0.05, 0.5), positive=True))
        return ('neg', e) if rng.chance(0.4) else e
    if family == 1:
        # A wavy tilted plane: n·x − d + A sin(ω x_k).
        nv = unit([rng.uniform(-1, 1) for _ in range(3)])
        e = None
        for k in range(3):
            t = ('mul', num(rnd(nv[k], 3)), pt[k])
            e = t if e is None else ('add', e, t)
        k = rng.below(3)
        amp = r.value(rnd(rng.uniform(0.02, 0.2), 3), positive=True, p=0.4)
        w = rnd(rng.uniform(0.5, 2.0), 2)
        e = ('add', ('sub', e, num(rnd(dot(nv, p0), 3))), ('mul', amp, ('sin', ('mul', num(w), pt[k]))))
        return e
    if family == 2:
        # A paraboloid along axis k: x_k − h − b (x_i² + x_j²), or its cosine cousin.
        k = rng.below(3)
        i, j = [m for m in range(3) if m != k]
        b = r.value(rnd(rng.uniform(-1.0, 1.0), 3), p=0.3)
        h = num(rnd(p0[k] - rng.uniform(-0.2, 0.2), 3))
        if rng.chance(0.5):
            bump = ('add', ('powi', pt[i], 2), ('mul', pt[j], pt[j]))
        else:
            bump = ('mul', ('cos', pt[i]), ('cos', ('mul', num(0.7), pt[j])))
        e = ('sub', ('sub', pt[k], h), ('mul', b, bump))
        return ('neg', e) if rng.chance(0.4) else e
    # A saddle with a slope: x_i x_j + s x_k − c, never flat.
    k = rng.below(3)
    i, j = [m for m in range(3) if m != k]
    s = num(rnd(rng.uniform(0.5, 1.5) * (1 if rng.chance(0.5) else -1), 3))
    e = ('add', ('mul', pt[i], pt[j]), ('mul', s, pt[k]))
    c = rnd(p0[i] * p0[j] + r.ev(s) * p0[k], 3)
    return ('sub', e, r.value(c, p=0.3))


def item_rows(item):
    """(row name, unilateral) of each row of a constraint item."""
    kind, name = item['kind'], item['name']
    if kind in ('plane', 'sphere', 'cylinder', 'surface'):
        return [(name, not item['bilateral'])]
    if kind == 'closure':
        return [(name + '_' + a, False) for a in item['axes']] + \
               [(name + '_r' + a, False) for a in item['align']]
    return [(name, False)]


def stationary_off_joint(r, samples, f):
    """Whether the origin of frame `f` stays put at a distance from the origin of a moving joint
    above it (so it lies on that joint's axis)."""
    if max(norm(sub3(s[f][1], samples[0][f][1])) for s in samples) > 1e-9:
        return False
    by_child = {j['child']: j for j in r.joints}
    link = f if f in by_child or f == r.links_by_order[0] else next(
        x['link'] for x in r.frames if x['name'] == f)
    while link in by_child:
        j = by_child[link]
        if j['kind'] != 'fixed' and norm(sub3(samples[0][f][1], samples[0][j['child']][1])) > 1e-9:
            return True
        link = j['parent']
    return False


# Trees redrawn because a frame's origin stays put while the frame turns (see gen_robot).
REDRAWN = []


def gen_robot(index, rng):
    check_rng = SplitMix64(SEED ^ (index * 0x9E3779B97F4A7C15 & MASK))
    while True:
        r = Robot(index, rng)
        gen_tree(r)
        ATTR_NAMES['coord'] = coord_name(r)
        configs = [r.random_q(check_rng) for _ in range(VALIDATION_CONFIGS)]
        samples = [r.poses(q) for q in configs]
        # A frame below a moving joint whose origin does not move (it lies on every joint axis
        # above it, e.g. `axis = x` then `xyz = [a, 0, 0]`) has a linear Jacobian block that is
        # zero in exact arithmetic and rounding (1e-16) in the reference: check_robot measures
        # that block against a floor of 1e-6 of the whole Jacobian, which such rounding can
        # exceed by its 1e-10 tolerance when the Jacobian's entries are below 1. Such trees are
        # redrawn (and counted in the feature mix).
        still = [f for f in r.moving_frames() if stationary_off_joint(r, samples, f)]
        if not still:
            break
        REDRAWN.append((r.name, still))
    gen_springs(r, samples)
    gen_constraints(r, samples)
    r.generic = rng.chance(0.2)
    if r.generic and not r.params:
        # A generic struct needs a field of its scalar: a mass through a parameter.
        link = r.links[-1]
        link['mass'] = ('par', r.param(rng.uniform(0.1, 3.0)))
    return r


# ---------------------------------------------------------------------------------------------
# Rust source.


def attr_vec(v):
    return '[%s]' % ', '.join(attr(x) for x in v)


def robot_attributes(r):
    out = []
    if r.gravity is not None:
        out.append('gravity = %s' % attr_vec(r.gravity))
    for l in r.links_declared:
        s = 'link(%s' % l['name']
        if l['mass'] is not None:
            s += ', mass = %s' % attr(l['mass'])
        if l['com'] is not None:
            s += ', com = %s' % attr_vec(l['com'])
        out.append(s + ')')
    for j in r.joints:
        s = 'joint(%s, %s, parent = %s, child = %s' % (j['name'], j['kind'], j['parent'], j['child'])
        if j['axis'] is not None:
            a = j['axis']
            s += ', axis = %s' % (a[1] if a[0] == 'named' else '[%s]' % ', '.join(lit(x) for x in a[1]))
        if j['xyz'] is not None:
            s += ', xyz = %s' % attr_vec(j['xyz'])
        if j['rpy'] is not None:
            s += ', rpy = %s' % attr_vec(j['rpy'])
        if j['limits'] is not None:
            s += ', limits = [%s, %s]' % (lit(j['limits'][0]), lit(j['limits'][1]))
        if j['effort'] is not None:
            s += ', effort = %s' % lit(j['effort'])
        out.append(s + ')')
    for f in r.frames:
        s = 'frame(%s, link = %s, xyz = %s' % (f['name'], f['link'], attr_vec(f['xyz']))
        if f['rpy'] is not None:
            s += ', rpy = %s' % attr_vec(f['rpy'])
        out.append(s + ')')
    if r.wrenches:
        out.append('wrench(%s)' % ', '.join(r.wrenches))
    for s in r.springs:
        if s['kind'] == 'joint':
            out.append('spring(%s, joint = %s, stiffness = %s, rest = %s)' % (
                s['name'], s['joint'], attr(s['stiffness']), attr(s['rest'])))
        elif s['kind'] == 'frames':
            out.append('spring(%s, between = [%s, %s], stiffness = %s, rest_length = %s)' % (
                s['name'], s['a'], s['b'], attr(s['stiffness']), attr(s['rest_length'])))
        else:
            out.append('spring(%s, between = [%s, %s], force = %s)' % (
                s['name'], s['a'], s['b'], attr(s['force'])))
    for c in r.constraints:
        out.append(constraint_attribute(r, c))
    return out


def constraint_attribute(r, c):
    kind, name = c['kind'], c['name']
    if kind == 'plain':
        return 'constraint(%s = %s)' % (name, attr(c['expr']))
    if kind in ('plane', 'sphere', 'cylinder', 'surface'):
        s = 'contact(%s, frame = %s, ' % (name, c['frame'])
        if kind == 'plane':
            s += 'plane = %s' % attr_vec(c['normal'])
            if c['offset'] is not None:
                s += ', offset = %s' % attr(c['offset'])
        elif kind == 'sphere':
            s += 'sphere = %s, radius = %s' % (attr_vec(c['center']), attr(c['radius']))
        elif kind == 'cylinder':
            s += 'cylinder = %s' % attr_vec(c['axis'])
            if c['through'] is not None:
                s += ', through = %s' % attr_vec(c['through'])
            s += ', radius = %s' % attr(c['radius'])
        else:
            s += 'surface = %s' % attr(c['psi'])
        if c['inside']:
            s += ', inside'
        if c['bilateral']:
            s += ', bilateral'
        return s + ')'
    if kind == 'closure':
        s = 'closure(%s, frames = [%s, %s]' % (name, c['a'], c['b'])
        if not c['omit_axes']:
            s += ', axes = [%s]' % ', '.join(c['axes'])
        if c['align']:
            s += ', align = [%s]' % ', '.join(c['align'])
        return s + ')'
    if kind == 'distance':
        return 'distance(%s, frames = [%s, %s], length = %s)' % (name, c['a'], c['b'], attr(c['length']))
    s = 'coupling(%s, joint = %s, source = %s' % (name, r.coords[c['joint']], r.coords[c['source']])
    if c['ratio'] is not None:
        s += ', ratio = %s' % attr(c['ratio'])
    if c['offset'] is not None:
        s += ', offset = %s' % attr(c['offset'])
    return s + ')'


def rust_names(r):
    return {
        'par': lambda k: 'r.p%d' % k,
        'coord': lambda i: 'q[%d]' % i,
        'fpos': lambda f, k: 'pos(rr, q, "%s")[%d]' % (f, k),
        'pt': lambda k: 'p[%d]' % k,
    }


def rust(r, e):
    return render(e, 'rust', rust_names(r))


def rust_vec(r, v):
    if v is None:
        return '[0.0; 3]'
    return '[%s]' % ', '.join(rust(r, x) for x in v)


def expected_rows(r):
    out = []
    for c in r.constraints:
        kind = c['kind']
        if kind == 'plain':
            out.append('plain(%s)' % rust(r, c['expr']))
        elif kind == 'plane':
            d = '0.0' if c['offset'] is None else rust(r, c['offset'])
            out.append('plane(%s, %s, pos(rr, q, "%s"))' % (rust_vec(r, c['normal']), d, c['frame']))
        elif kind == 'sphere':
            out.append('sphere(%s, %s, %s, pos(rr, q, "%s"))' % (
                rust_vec(r, c['center']), rust(r, c['radius']), 'true' if c['inside'] else 'false', c['frame']))
        elif kind == 'cylinder':
            through = rust_vec(r, c['through'])
            out.append('cylinder(%s, %s, %s, %s, pos(rr, q, "%s"))' % (
                rust_vec(r, c['axis']), through, rust(r, c['radius']),
                'true' if c['inside'] else 'false', c['frame']))
        elif kind == 'surface':
            out.append('{\n                let p = pos(rr, q, "%s");\n                surface(%s, [%s])\n            }' % (
                c['frame'], rust(r, c['psi']), ', '.join(rust(r, g) for g in c['grad'])))
        elif kind == 'closure':
            for a in c['axes']:
                out.append('closure_position(pos(rr, q, "%s"), pos(rr, q, "%s"), %d)' % (
                    c['a'], c['b'], AXES.index(a)))
            for a in c['align']:
                out.append('closure_rotation(rot(rr, q, "%s"), rot(rr, q, "%s"), %d)' % (
                    c['a'], c['b'], AXES.index(a)))
        elif kind == 'distance':
            out.append('distance(pos(rr, q, "%s"), pos(rr, q, "%s"), %s)' % (
                c['a'], c['b'], rust(r, c['length'])))
        else:
            ratio = '1.0' if c['ratio'] is None else rust(r, c['ratio'])
            offset = '0.0' if c['offset'] is None else rust(r, c['offset'])
            out.append('coupling(q, %d, %d, %s, %s)' % (c['joint'], c['source'], ratio, offset))
    return out


JOINT_TYPES = {'revolute': 'Revolute', 'prismatic': 'Prismatic', 'fixed': 'Fixed'}


def reference_builder(r):
    lines = ['RefRobot::builder("%s")' % r.name]
    if r.gravity is not None:
        lines.append('.gravity(%s)' % rust_vec(r, r.gravity))
    for l in r.links_declared:
        mass = '0.0' if l['mass'] is None else rust(r, l['mass'])
        lines.append('.link("%s", %s, %s)' % (l['name'], mass, rust_vec(r, l['com'])))
    for j in r.joints:
        a = j['axis_vec'] or [1.0, 0.0, 0.0]
        s = '.joint(RefJoint::new("%s", JointType::%s, "%s", "%s", pose_xyz_rpy(%s, %s), Vector3::new(%s))' % (
            j['name'], JOINT_TYPES[j['kind']], j['parent'], j['child'], rust_vec(r, j['xyz']),
            rust_vec(r, j['rpy']), ', '.join(lit(x) for x in a))
        if j['limits'] is not None:
            s += '.with_limits(%s, %s)' % (lit(j['limits'][0]), lit(j['limits'][1]))
        lines.append(s + ')')
    for f in r.frames:
        lines.append('.frame("%s", "%s", %s, %s)' % (f['name'], f['link'], rust_vec(r, f['xyz']), rust_vec(r, f['rpy'])))
    for s in r.springs:
        if s['kind'] == 'joint':
            lines.append('.joint_spring("%s", "%s", %s, %s)' % (s['name'], s['joint'], rust(r, s['stiffness']), rust(r, s['rest'])))
        elif s['kind'] == 'frames':
            lines.append('.frame_spring("%s", "%s", "%s", %s, %s)' % (
                s['name'], s['a'], s['b'], rust(r, s['stiffness']), rust(r, s['rest_length'])))
        else:
            lines.append('.force_spring("%s", "%s", "%s", %s)' % (s['name'], s['a'], s['b'], rust(r, s['force'])))
    lines.append('.build()')
    lines.append('.expect("%s: reference robot")' % r.name)
    return lines


def limit_text(j):
    if j['limits'] is None:
        return '(f64::NEG_INFINITY, f64::INFINITY)'
    return '(%s, %s)' % (lit(j['limits'][0]), lit(j['limits'][1]))


def robot_source(r):
    ty = r.name + ('<T>' if r.generic else '')
    scalar = 'T' if r.generic else 'f64'
    fields = ''.join('    p%d: %s,\n' % (k, scalar) for k in range(len(r.params)))
    attrs = ''.join('#[statics(%s)]\n' % a for a in robot_attributes(r))
    body = '{\n%s}' % fields if r.params else ';'
    if r.params:
        struct = 'struct %s %s\n' % (ty, body)
    else:
        struct = 'struct %s;\n' % r.name
    inst_ty = r.name + ('::<f64>' if r.generic else '')
    if r.params:
        init = '%s {\n%s    }' % (inst_ty, ''.join('        p%d: %s,\n' % (k, lit(v)) for k, v in enumerate(r.params)))
    else:
        init = r.name
    rows = []
    for c in r.constraints:
        rows += item_rows(c)
    names = ', '.join('"%s"' % n for n, _ in rows)
    unilateral = ', '.join('true' if u else 'false' for _, u in rows)
    limits = ', '.join(limit_text(r.joint(c)) for c in r.coords)
    expected = expected_rows(r)
    builder = '\n        '.join(reference_builder(r))
    s = []
    s.append('/// %s' % describe(r))
    s.append('#[derive(ConstrainedStatics)]')
    s.append(attrs + struct)
    s.append('fn check_%s(stats: &mut Stats) {' % r.name.lower())
    s.append('    let r = &%s;' % init)
    s.append('    let reference = %s;' % builder)
    s.append('    let spec = Spec {')
    s.append('        name: "%s",' % r.name)
    s.append('        seed: %d,' % (0x17_0000 + r.index))
    s.append('        constraint_names: &[%s],' % names)
    s.append('        unilateral: &[%s],' % unilateral)
    s.append('        limits: &[%s],' % limits)
    s.append('        wrench_frames: &[%s],' % ', '.join('"%s"' % w for w in r.wrenches))
    s.append('    };')
    rr_used = any(re.search(r'\brr\b', e) for e in expected)
    q_used = any(re.search(r'\bq\b', e) for e in expected)
    s.append('    let expected = |%s: &RefRobot, %s: &[f64]| -> Vec<Row> {' % (
        'rr' if rr_used else '_rr', 'q' if q_used else '_q'))
    if expected:
        s.append('        vec![\n%s\n        ]' % ',\n'.join('            ' + e for e in expected))
    else:
        s.append('        Vec::new()')
    s.append('    };')
    s.append('    run(r, &reference, &spec, &expected, stats);')
    s.append('}\n')
    return '\n'.join(s)


def describe(r):
    moving = len(r.coords)
    fixed = len(r.joints) - moving
    kinds = {}
    for c in r.constraints:
        kinds[c['kind']] = kinds.get(c['kind'], 0) + 1
    parts = ['%d moving joint%s' % (moving, '' if moving == 1 else 's')]
    if fixed:
        parts.append('%d fixed' % fixed)
    parts.append('%d frame%s' % (len(r.frames), '' if len(r.frames) == 1 else 's'))
    if r.springs:
        parts.append('springs: ' + ', '.join(s['kind'] for s in r.springs))
    if r.constraints:
        parts.append('constraints: ' + ', '.join(c['kind'] for c in r.constraints))
    if r.generic:
        parts.append('generic')
    return r.name + ': ' + '; '.join(parts) + '.'


def feature_mix(robots):
    mix = {}

    def bump(k, n=1):
        mix[k] = mix.get(k, 0) + n

    for r in robots:
        bump('robots')
        bump('moving joints %d' % len(r.coords))
        bump('generic over T', r.generic)
        bump('joint revolute', sum(j['kind'] == 'revolute' for j in r.joints))
        bump('joint prismatic', sum(j['kind'] == 'prismatic' for j in r.joints))
        bump('joint fixed', sum(j['kind'] == 'fixed' for j in r.joints))
        bump('axis named', sum(j['axis'] is not None and j['axis'][0] == 'named' for j in r.joints))
        bump('axis vector', sum(j['axis'] is not None and j['axis'][0] == 'vec' for j in r.joints))
        bump('joint limits', sum(j['limits'] is not None for j in r.joints))
        bump('extra frames', len(r.frames))
        bump('wrench sites', len(r.wrenches))
        bump('parameters (struct fields)', len(r.params))
        bump('custom gravity', r.gravity is not None)
        bump('robots with springs', bool(r.springs))
        bump('robots with constraints', bool(r.constraints))
        bump('robots with wrench sites', bool(r.wrenches))
        for s in r.springs:
            k = s['kind']
            if k == 'frames':
                k = 'frames, rest_length 0' if zero(s['rest_length']) else 'frames, rest_length > 0'
            bump('spring ' + k)
        for c in r.constraints:
            k = c['kind']
            if k in ('sphere', 'cylinder') and c['inside']:
                k += ' inside'
            bump('constraint ' + k)
            if c['kind'] in ('plane', 'sphere', 'cylinder', 'surface') and c['bilateral']:
                bump('constraint contact bilateral')
        bump('constraint rows', sum(len(item_rows(c)) for c in r.constraints))
    return mix


HEADER = '''\
// @generated by `python3 tests/random/generate.py` (seed {seed:#x}): do not edit by hand.
//
// {count} random robots, each a `#[derive(ConstrainedStatics)]` struct, the same robot from
// `statics_reference`'s builder, and its constraint rows from the reference's poses; checked by
// `tests/random_robots.rs`.
//
// Feature mix:
{mix}

// Generated code: quarter turns written as numbers (1.5707963267948966, as robot files write
// them), and one `#[statics(...)]` attribute per item, which clippy's `duplicated_attributes`
// reads as repeats of one attribute (`link(a, mass = 1.0)` and `link(b, mass = 2.0)`).
#![allow(clippy::approx_constant, clippy::duplicated_attributes)]

use super::{{
    closure_position, closure_rotation, coupling, cylinder, distance, plain, plane, pos, rot, run,
    sphere, surface, Row, Spec, Stats,
}};
use constrained_statics::nalgebra::Vector3;
use constrained_statics::ConstrainedStatics;
use statics_reference::{{pose_xyz_rpy, JointType, RefJoint, RefRobot}};

/// Every robot, in order.
pub const ROBOTS: usize = {count};

/// Checks every robot, adding to `stats`; robots `first..last` only.
pub fn check_all(stats: &mut Stats, first: usize, last: usize) {{
    let all: [fn(&mut Stats); {count}] = [
{table}
    ];
    for check in &all[first..last] {{
        check(stats);
    }}
}}

'''


def main():
    global COUNT, SEED, MOVING_WEIGHTS, LARGE
    # For exploration only (the checked-in file is written without options): another number of
    # robots, another seed, or bigger, denser robots (slower to build).
    if '--count' in sys.argv:
        COUNT = int(sys.argv[sys.argv.index('--count') + 1])
    if '--seed' in sys.argv:
        SEED = int(sys.argv[sys.argv.index('--seed') + 1], 0)
    if '--heavy' in sys.argv:
        MOVING_WEIGHTS, LARGE = [14, 20, 20, 16, 12, 10, 8], 99
    rng = SplitMix64(SEED)
    robots = []
    for i in range(COUNT):
        r = gen_robot(i, rng)
        # The links after the base (which the grammar declares first) in a shuffled order in a
        # third of the robots.
        rest = list(r.links[1:])
        if rng.chance(0.33):
            rng.shuffle(rest)
        r.links_declared = [r.links[0]] + rest
        robots.append(r)
    mix = feature_mix(robots)
    mix['trees redrawn (a frame origin fixed in space)'] = len(REDRAWN)
    mix_text = '\n'.join('//   %-32s %d' % (k, v) for k, v in sorted(mix.items()))
    table = '\n'.join('        check_%s,' % r.name.lower() for r in robots)
    out = [HEADER.format(seed=SEED, count=COUNT, mix=mix_text, table=table)]
    for r in robots:
        ATTR_NAMES['coord'] = coord_name(r)
        out.append(robot_source(r))
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'robots.rs')
    text = '\n'.join(out).rstrip('\n') + '\n'
    with open(path, 'w', encoding='utf-8', newline='\n') as f:
        f.write(text)
    if '--stats' in sys.argv:
        print(mix_text)
    print('wrote %s: %d robots, %d lines' % (path, COUNT, text.count('\n')))


if __name__ == '__main__':
    main()
