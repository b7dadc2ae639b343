// Written by `STATICS_WRITE_MUTANTS=1 cargo test -p statics-macros --lib write_accepted_mutants -- --ignored`
// (statics-macros/src/tests/fuzz.rs): 240 mutants of the workspace's derive inputs that the
// derive accepts, each in its own module. Do not edit.

pub mod m0 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (constraint (wall = ee . x - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 }
}

pub mod m1 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (ground) , link (crank , mass = 1.0 , com = [a / 2.0 , 0.0 , 0.0]) , link (coupler , mass = 2.0 , com = [b / 2.0 , 0.0 , 0.0]))] # [statics (link (rocker , mass = 1.5 , com = [c / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = ground , child = crank , axis = z))] # [statics (joint (q2 , revolute , parent = crank , child = coupler , axis = z , xyz = [a , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = ground , child = rocker , axis = z , xyz = [d , 0.0 , - 0.0]))] # [statics (frame (coupler_end , link = coupler , xyz = [b , 0.0 , 0.0]) , frame (rocker_end , link = rocker , xyz = [c , 0.0 , 0.0]))] # [statics (closure (loop , frames = [coupler_end , rocker_end] , axes = [x , y]))] struct Mutant { a : f64 , b : f64 , c : f64 , d : f64 , }
}

pub mod m2 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (turret , mass = 4.0 , com = [0.0 , 0.0 , 0.1]) , link (upper , mass = 2.5 , com = [0.2 , 0.0 , 0.0]) , link (fore , mass = 1.5 , com = [0.15 , 0.0 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , 0.4]))] # [statics (joint (shoulder , revolute , parent = turret , child = upper , axis = y , xyz = [0.0 , 0.0 , 0.1]))] # [statics (joint (elbow , revolute , parent = upper , child = fore , axis = y , xyz = [0.4 , 0.0 , 0.0]))] # [statics (frame (tip , link = fore , xyz = [0.3 , 0.0 , 0.0]) , wrench (tip))] # [statics (contact (ball , frame = tip , sphere = [cx , cy , cz] , radius = r))] pub struct Mutant { # [doc = " Sphere centre x, m."] pub cx : f64 , # [doc = " Sphere centre y, m."] pub cy : f64 , # [doc = " Sphere centre z, m."] pub cz : f64 , # [doc = " Sphere radius, m."] pub r : f64 , }
}

pub mod m3 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (crate = "renamed_statics")] # [statics (link (base) , link (a , mass = num , com = [lambda , 0.0 , t0]) , link (b , mass = 1.0 , com = [s1 , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = a , axis = y))] # [statics (joint (wrenches , revolute , parent = a , child = b , axis = y , xyz = [c1 , 0.0 , 0.0]))] # [statics (frame (tip , link = b , xyz = [1.0 , 0.0 , 0.0]) , wrench (tip))] # [statics (constraint (lambda_c = tip . z - lambda))] struct Mutant { num : f64 , lambda : f64 , t0 : f64 , s1 : f64 , c1 : f64 , }
}

pub mod m4 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/a1.urdf" , base = floating)] # [statics (wrench (FR_foot , FL_foot , RR_foot , RL_foot))] struct Mutant ;
}

pub mod m5 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_link7 = m7))] struct Mutant { m7 : f64 , }
}

pub mod m6 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (a , mass = 1e-200 , com = [0.2 , 0.01 , 0.0]) , link (b , mass = 2.0 , com = [0.15 , 0.0 , - 0.02]))] # [statics (link (c , mass = m3 , com = [0.0 / 2.0 , 0.0 , l3]))] # [statics (joint (j1 , revolute , parent = base , child = a , axis = y , xyz = [0.0 , 0.0 , 0.3]))] # [statics (joint (j2 , revolute , parent = a , child = b , axis = y , xyz = [0.4 , 0.0 , 0.0]))] # [statics (joint (j3 , revolute , parent = b , child = c , axis = - y , xyz = [0.3 , 0.0 , 0.0] , rpy = [0.0 , 0.3 , 0.0]))] # [statics (frame (tip , link = c , xyz = [l3 , 0.0 , 0.0]) , wrench (tip))] # [statics (constraint (height = tip . z - h , reach = powi (tip . x , 2) + tip . y * tip . y - r * r))] struct Mutant { l3 : f64 , m3 : f64 , h : f64 , r : f64 , }
}

pub mod m7 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = m_hand))] # [statics (wrench (panda_hand_tcp) , constraint (flange_height = panda_link8 . z - 0.3))] struct Mutant { m_hand : f64 }
}

pub mod m8 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (body , mass = 3.0 , com = [0.1 , 0.2 , 0.3]) , link (tail , mass = 0.5 , com = [0.3 , 0.0 , 0.0]) , joint (free , floating , child = body) , joint (wag , revolute , parent = body , child = tail , axis = z) ,)] struct Mutant ;
}

pub mod m9 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (constraint (wall = ee . x - x0))] struct Mutant < T > { l1 : T , l2 : T , m1 : T , m2 : T , g : T , x0 : T , }
}

pub mod m10 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.0 , - g])] # [statics (link (base) , link (turret , mass = 4.0 , com = [0.0 , 0.0 , 0.1]) , link (arm , mass = 2.5 , com = [0.2 , 0.0 , 0.0]))] # [statics (link (slider , mass = ms , com = [0.05 , 0.02 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , h]))] # [statics (joint (pitch , revolute , parent = turret , child = arm , axis = y , xyz = [0.1 , 0.0 , 0.2] , rpy = [0.2 , 0.0 , 0.0]))] # [statics (joint (extend , prismatic , parent = arm , child = slider , axis = x , xyz = [0.3 , 0.0 , 0.0] , rpy = [0.0 , 0.0 , 0.4]))] # [statics (frame (tool , link = slider , xyz = [0.1 , 0.0 , 0.05] , rpy = [0.1 , 0.2 , 0.3]) , wrench (tool , arm))] # [statics (constraint (table = tool . z - 0.1 , coupling = pitch - 0.5 * yaw + extend * extend))] struct Mutant { h : f64 , ms : f64 , g : f64 , }
}

pub mod m11 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]) , link (crank , mass = mc , com = [r / 2.0 , 0.0 , 0.0]) , link (coupler , mass = mp , com = [l1 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = base , child = crank , axis = z))] # [statics (joint (q4 , revolute , parent = crank , child = coupler , axis = z , xyz = [r , 0.0 , 0.0]))] # [statics (frame (coupler_end , link = coupler , xyz = [l1 , 0.0 , 0.0]) , frame (fore_pin , link = fore , xyz = [r , 0.0 , 0.0]) , frame (anchor1 , link = base , xyz = [0.0 , a1 , 0.0]) , frame (anchor2 , link = base , xyz = [0.0 , a2 , 0.0]) , frame (eye1 , link = upper , xyz = [b1 , 0.0 , 0.0]) , frame (eye2 , link = crank , xyz = [b2 , 0.0 , 0.0]))] # [statics (closure (parallelogram , frames = [coupler_end , fore_pin] , axes = [x , y]))] # [statics (spring (upper_spring , between = [anchor1 , eye1] , stiffness = k1 , rest_length = 0.0))] # [statics (spring (fore_spring , between = [anchor2 , eye2] , stiffness = k2 , rest_length = 0.0))] pub struct Mutant { pub l1 : f64 , pub l2 : f64 , pub r : f64 , pub m1 : f64 , pub m2 : f64 , pub mc : f64 , pub mp : f64 , pub g : f64 , pub a1 : f64 , pub a2 : f64 , pub b1 : f64 , pub b2 : f64 , pub k1 : f64 , pub k2 : f64 , }
}

pub mod m12 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0) , contact (floor , frame = ee , plane = [0.0 , 1.0 , 0.0] , offset = y0) , contact (ramp , frame = ee , plane = [- sin (alpha) , cos (alpha) , 0.0] , offset = d))] pub struct Mutant { # [doc = " Upper-arm length, m."] pub l1 : f64 , # [doc = " Forearm length, m."] pub l2 : f64 , # [doc = " Upper-arm mass, kg."] pub m1 : f64 , # [doc = " Forearm mass, kg."] pub m2 : f64 , # [doc = " Gravitational acceleration, m/s²."] pub g : f64 , # [doc = " Wall position, m."] pub x0 : f64 , # [doc = " Floor height, m."] pub y0 : f64 , # [doc = " Ramp inclination, rad."] pub alpha : f64 , # [doc = " Ramp offset `n\u{302}·p`, m."] pub d : f64 , }
}

pub mod m13 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (turret , mass = 4.0 , com = [0.0 , 0.0 , 0.1]) , link (arm , mass = 2.5 , com = [0.2 , 0.0 , 0.0]))] # [statics (link (fore , mass = 1.5 , com = [0.15 , 0.0 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , 0.4]))] # [statics (joint (shoulder , revolute , parent = turret , child = arm , axis = y , xyz = [0.0 , 0.0 , 0.1]))] # [statics (joint (elbow , revolute , parent = arm , child = fore , axis = y , xyz = [0.4 , 0.0 , 0.0]))] # [statics (frame (tip , link = fore , xyz = [0.3 , 0.0 , (0.0)]) , wrench (tip))] # [statics (contact (ball , frame = tip , sphere = [cx , 0.1 , 0.2] , radius = r))] # [statics (contact (bowl , frame = tip , sphere = [cx , 0.1 , 0.2] , radius = r , inside))] # [statics (contact (pipe , frame = tip , cylinder = [0.0 , 1.0 , 1.0] , through = [0.5 , 0.0 , 0.3] , radius = 0.1))] # [statics (contact (blob , frame = tip , surface = (x - cx) * (x - cx) + (y - 0.1) * (y - 0.1) + (z - 0.2) * (z - 0.2) - r * r , bilateral))] # [statics (closure (weld , frames = [tip , arm] , axes = [x , z] , align = [y , z]))] # [statics (distance (rod , frames = [tip , turret] , length = 0.5) , coupling (gear , joint = elbow , source = shoulder , ratio = - 2.0 , offset = 0.1))] struct Mutant { cx : f64 , r : f64 , }
}

pub mod m14 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/talos_reduced.urdf" , base = floating)] # [statics (frames = [left_sole_link , right_sole_link , gripper_left_base_link])] # [statics (wrench (left_sole_link , right_sole_link , gripper_left_base_link))] struct Mutant ;
}

pub mod m15 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (frame (post , link = panda_link0 , xyz = [0.0 , 0.0 , 0.6]) , frame (eye , link = panda_link2 , xyz = [0.0 , - 0.15 , 0.0]))] # [statics (spring (shoulder , between = [post , eye] , stiffness = k_shoulder , rest_length = 0.0))] # [statics (spring (elbow , joint = panda_joint4 , stiffness = k_elbow , rest = - 1.5))] # [statics (spring (finger , joint = panda_finger_joint2 , stiffness = 200.0 , rest = 0.01))] # [statics (spring (strut , between = [panda_link0 , panda_hand_tcp] , force = strut_force))] # [statics (spring (coil , between = [panda_link1 , panda_link5] , stiffness = 150.0 , rest_length = 0.3))] struct Mutant { k_shoulder : f64 , k_elbow : f64 , strut_force : f64 , }
}

pub mod m16 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "statics-bench/robots/chain_16.urdf" , form = straight)] struct Mutant ;
}

pub mod m17 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = m_hand))] # [statics (wrench (panda_hand_tcp) , constraint (flange_height = panda_link8 . z - 0.3))] struct Mutant { m_hand : f64 , }
}

pub mod m18 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , }
}

pub mod m19 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (l1_link , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (l2_link , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]) , link (l3_link , mass = m3 , com = [l3 / (2.0) , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = l1_link , axis = z))] # [statics (joint (q2 , revolute , parent = l1_link , child = l2_link , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = l2_link , child = l3_link , axis = z , xyz = [l2 , 0.0 , 0.0]))] # [statics (frame (tip , link = l3_link , xyz = [l3 , 0.0 , 0.0]))] # [statics (contact (wrist_on_wall , frame = l3_link , plane = [- 1.0 , 0.0 , 0.0] , offset = - xw) , contact (tip_on_floor , frame = tip , plane = [0.0 , 1.0 , 0.0] , offset = yf))] pub struct Mutant { # [doc = " Link 1 length, m."] pub l1 : f64 , # [doc = " Link 2 length, m."] pub l2 : f64 , # [doc = " Link 3 length, m."] pub l3 : f64 , # [doc = " Link 1 mass, kg."] pub m1 : f64 , # [doc = " Link 2 mass, kg."] pub m2 : f64 , # [doc = " Link 3 mass, kg."] pub m3 : f64 , # [doc = " Gravitational acceleration, m/s²."] pub g : f64 , # [doc = " Wall position, m."] pub xw : f64 , # [doc = " Floor height, m."] pub yf : f64 , }
}

pub mod m20 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m21 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/talos_reduced.urdf")] struct Mutant ;
}

pub mod m22 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (base = floating)] # [statics (link (torso , mass = 10.0 , com = [0.0 , 0.0 , 0.1]) , link (leg , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]))] # [statics (joint (hip , revolute , parent = torso , child = leg , axis = y))] # [statics (frame (foot , link = leg , xyz = [0.0 , 0.0 , - 0.4]) ,)] # [statics (contact (ground , frame = foot , plane = [0.0 , 0.0 , 1.0] , friction = 0.6))] struct Mutant ;
}

pub mod m23 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000022250738585072014 , - g])] # [statics (link (base) , link (turret , mass = 4.0 , com = [0.0 , 0.0 , 0.1]) , link (arm , mass = 2.5 , com = [0.2 , 0.0 , 0.0]))] # [statics (link (slider , mass = ms , com = [0.05 , 0.02 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , h]))] # [statics (joint (pitch , revolute , parent = turret , child = arm , axis = y , xyz = [0.1 , 0.0 , 0.2] , rpy = [0.2 , 0.0 , 0.0]))] # [statics (joint (extend , prismatic , parent = arm , child = slider , axis = x , xyz = [0.3 , 0.0 , 0.0] , rpy = [0.0 , 0.0 , 0.4]))] # [statics (frame (tool , link = slider , xyz = [0.1 , 0.0 , 0.05] , rpy = [0.1 , 0.2 , 0.3]) , wrench (tool , arm))] # [statics (constraint (table = tool . z - 0.1 , coupling = pitch - 0.5 * yaw + extend * extend))] struct Mutant { h : f64 , ms : f64 , g : f64 , }
}

pub mod m24 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/torso_two_arms.urdf")] struct Mutant ;
}

pub mod m25 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (ground) , link (l1 , mass = 1.0 , com = [0.2 , 0.0 , 0.0]) , link (l2 , mass = 1.0 , com = [0.25 , 0.0 , 0.0]))] # [statics (link (r1 , mass = 1.0 , com = [0.2 , 0.0 , 0.0]) , link (r2 , mass = 1.0 , com = [0.25 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = ground , child = l1 , axis = z))] # [statics (joint (q2 , revolute , parent = l1 , child = l2 , axis = z , xyz = [0.4 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = ground , child = r1 , axis = z , xyz = [d , 0.0 , 0.0]))] # [statics (joint (q4 , revolute , parent = r1 , child = r2 , axis = z , xyz = [0.4 , 0.0 , 0.0]))] # [statics (frame (left_end , link = l2 , xyz = [0.5 , 0.0 , 0.0]) , frame (right_end , link = r2 , xyz = [0.5 , 0.0 , 0.0]) , wrench (left_end))] # [statics (closure (tip , frames = [left_end , right_end] , axes = [x ,]))] struct Mutant { d : f64 , }
}

pub mod m26 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/hand.urdf")] struct Mutant ;
}

pub mod m27 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (ground) , link (crank , mass = m1 , com = [a / 2.0 , 0.0 , 0.0]) , link (coupler , mass = m2 , com = [b / 2.0 , 0.0 , 0.0]) , link (rocker , mass = m3 , com = [c / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = ground , child = crank , axis = z))] # [statics (joint (q2 , revolute , parent = crank , child = coupler , axis = z , xyz = [a , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = ground , child = rocker , axis = z , xyz = [d , 0.0 , 0.0]))] # [statics (frame (coupler_end , link = coupler , xyz = [b , 0.0 , 0.0]) , frame (rocker_end , link = rocker , xyz = [c , 0.0 , 0.0]) , frame (load , link = coupler , xyz = [u , v , 0.0]) , wrench (load))] # [statics (closure (loop , frames = [coupler_end , rocker_end] , axes = [x , y]))] pub struct Mutant { # [doc = " Crank length, m."] pub a : f64 , # [doc = " Coupler length, m."] pub b : f64 , # [doc = " Rocker length, m."] pub c : f64 , # [doc = " Ground length (distance between the fixed pivots), m."] pub d : f64 , # [doc = " Crank mass, kg."] pub m1 : f64 , # [doc = " Coupler mass, kg."] pub m2 : f64 , # [doc = " Rocker mass, kg."] pub m3 : f64 , # [doc = " Payload point along the coupler, m."] pub u : f64 , # [doc = " Payload point across the coupler, m."] pub v : f64 , }
}

pub mod m28 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0) , contact (wall_again , frame = ee , plane = [1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m29 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (upper , mass = m) , link (fore , mass = m) , link (hand , mass = m))] # [statics (joint (shoulder , revolute , parent = base , child = upper , axis = z , limits = [- 0.5 * 3.0 , 1.5] , effort = 87.0 , velocity = 2.175))] # [statics (joint (elbow , prismatic , parent = upper , child = fore , axis = x , limits = [0.0 , 0.25]))] # [statics (joint (wrist , revolute , parent = fore , child = hand , axis = y , effort = 12.0))] struct Mutant { m : f64 , }
}

pub mod m30 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = m_hand))] struct Mutant { # [doc = " Mass of the hand and whatever it holds, kg (0.73 in the file)."] m_hand : f64 , }
}

pub mod m31 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics [urdf = "tests/robots/corpus/a1.urdf" , base = floating]] struct Mutant ;
}

pub mod m32 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (crate = "renamed_statics" , gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] struct Mutant { l : f64 , m : f64 , }
}

pub mod m33 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = m_hand , panda_link7 = m7))] struct Mutant { m_hand : f64 , m7 : f64 , }
}

pub mod m34 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = 179769313486231570000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000.0))] struct Mutant { # [doc = " Mass of the hand and whatever it holds, kg (0.73 in the file)."] m_hand : f64 , }
}

pub mod m35 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/torso_two_arms.urdf" , gravity = [0.0 , - 9.81 , 0.0])] struct Mutant ;
}

pub mod m36 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = m_hand))] # [statics (wrench (panda_hand_tcp))] struct Mutant { m_hand : f64 , }
}

pub mod m37 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (base) , link (bob , mass = 1.0 , com = [0.5 , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (post , link = base , xyz = [0.0 , 0.3 , 0.0]) , frame (tip , link = bob , xyz = [0.5 , 0.0 , 0.0]))] # [statics (spring (torsion , joint = q , stiffness = k , rest = 0.2))] # [statics (spring (balancer , between = [post , tip] , stiffness = 30.0 , rest_length = 0.0))] # [statics (spring (coil , between = [post , tip] , stiffness = 30.0 , rest_length = 0.1))] # [statics (spring (gas , between = [post , tip] , force = - 5.0))] struct Mutant { k : f64 , }
}

pub mod m38 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (tip , link = bob , xyz = [l , 0.0 , 0.0]))] # [statics (constraint (rail = tip . x - x0))] pub struct Mutant { # [doc = " Rod length, m."] pub l : f64 , # [doc = " Bob mass, kg."] pub m : f64 , # [doc = " Gravitational acceleration, m/s²."] pub g : f64 , # [doc = " Rail position, m."] pub x0 : f64 , }
}

pub mod m39 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/panda.urdf")] struct Mutant ;
}

pub mod m40 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (frame (anchor , link = panda_link1 , xyz = [0.0 , 0.0 , a]) , frame (eye , link = panda_link2 , xyz = [ex , ey , 0.0]))] # [statics (spring (shoulder , between = [anchor , eye] , stiffness = k , rest_length = l0))] struct Mutant < T > { # [doc = " Anchor height above the shoulder axis, m."] a : T , # [doc = " Eye on link 2 (`-y` runs along the upper arm), m."] ex : T , ey : T , # [doc = " Stiffness, N/m."] k : T , # [doc = " Free length, m."] l0 : T , }
}

pub mod m41 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (base) , link (upper , mass = 2.0 , com = [0.5 , 0.0 , 0.0]) , link (fore , mass = 1.0 , com = [0.35 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [1.0 , 0.0 , 0.0]))] # [statics (frame (post , link = base , xyz = [0.0 , a , 0.0]) , frame (tip , link = fore , xyz = [0.7 , 0.0 , 0.0]))] # [statics (spring (elbow , joint = q2 , stiffness = k2 , rest = r2))] # [statics (spring (parent , between = [post , fore] , stiffness = k1 , rest_length = 0.0))] # [statics (spring (coil , between = [post , tip] , stiffness = 50.0 , rest_length = l0))] # [statics (spring (gas , between = [post , tip] , force = f))] struct Mutant < T > { a : T , k1 : T , k2 : T , r2 : T , l0 : T , f : T , }
}

pub mod m42 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 0.0000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001 , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0) , contact (floor , frame = ee , plane = [0.0 , 1.0 , 0.0] , offset = y0) , contact (ramp , frame = ee , plane = [- sin (alpha) , cos (alpha) , 0.0] , offset = d))] pub struct Mutant { # [doc = " Upper-arm length, m."] pub l1 : f64 , # [doc = " Forearm length, m."] pub l2 : f64 , # [doc = " Upper-arm mass, kg."] pub m1 : f64 , # [doc = " Forearm mass, kg."] pub m2 : f64 , # [doc = " Gravitational acceleration, m/s²."] pub g : f64 , # [doc = " Wall position, m."] pub x0 : f64 , # [doc = " Floor height, m."] pub y0 : f64 , # [doc = " Ramp inclination, rad."] pub alpha : f64 , # [doc = " Ramp offset `n\u{302}·p`, m."] pub d : f64 , }
}

pub mod m43 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/g1_29dof_rev_1_0.urdf" , base = floating)] struct Mutant ;
}

pub mod m44 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (thigh , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (shin , mass = 1.0) , joint (x , prismatic , parent = base , child = thigh , axis = x) , joint (knee , revolute , parent = thigh , child = shin , axis = y , xyz = [0.0 , 0.0 , - 0.4]) , frame (toe , link = shin , xyz = [0.1 , 0.0 , - 0.4]) , frame (heel , link = shin , xyz = [- 0.1 , 0.0 , - 0.4]) , contact (toe_floor , frame = toe , plane = [0.0 , 0.0 , 1.0] , offset = - 0.8 , friction = mu) , contact (heel_floor , frame = heel , plane = [0.0 , 0.0 , 1.0] , offset = - 0.8 , friction = 0.4) , contact (rail , frame = shin , plane = [0.0 , 1.0 , 0.0] , bilateral) ,)] struct Mutant { mu : f64 , }
}

pub mod m45 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , }
}

pub mod m46 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/a1.urdf" , base = floating)] # [statics (wrench (FR_foot ,))] struct Mutant ;
}

pub mod m47 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (frame (probe , link = panda_hand_tcp , xyz = [0.0 , 0.0 , 0.1] , rpy = [0.0 , 0.0 , (0.5)]))] # [statics (wrench (panda_hand_tcp) , constraint (flange_plane = panda_link8 . z - 0.3))] struct Mutant ;
}

pub mod m48 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/mixed_joints.urdf" , urdf_mimic = constraint)] struct Mutant ;
}

pub mod m49 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/a1.urdf")] struct Mutant ;
}

pub mod m50 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (tip , link = bob , xyz = [l , 0.0 , 0.0]))] # [statics (constraint (rail = tip . x - x0))] struct Mutant { l : f64 , m : f64 , g : f64 , x0 : f64 , }
}

pub mod m51 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (self , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]))] # [statics (constraint (rail = ee . y - h))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , h : f64 , }
}

pub mod m52 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (base = floating , link (torso , mass = m_torso , com = [0.02 , - 0.01 , 0.15]) , link (thigh_l , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (shin_l , mass = 1.5 , com = [0.0 , 0.01 , - 0.2]) , link (thigh_r , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (arm , mass = 1.0 , com = [0.1 , 0.0 , 0.0]) , joint (hip_l , revolute , parent = torso , child = thigh_l , axis = y , xyz = [0.0 , 0.1 , 0.0]) , joint (knee_l , revolute , parent = thigh_l , child = shin_l , axis = [0.0 , 0.6 , 0.8] , xyz = [0.0 , 0.0 , - 0.4]) , joint (hip_r , revolute , parent = torso , child = thigh_r , axis = x , xyz = [0.0 , - 0.1 , 0.0] , rpy = [0.1 , 0.2 , 0.3]) , joint (shoulder , prismatic , parent = torso , child = arm , axis = z , xyz = [0.1 , 0.0 , 0.3]) , frame (foot_l , link = shin_l , xyz = [0.0 , 0.0 , - 0.4]) , frame (hand , link = arm , xyz = [0.25 , 0.0 , 0.0] , rpy = [0.0 , 0.5 , 0.0]) , wrench (hand , foot_l) , contact (ground , frame = foot_l , plane = [0.0 , 0.0 , 1.0]) , spring (knee_spring , joint = knee_l , stiffness = 30.0 , rest = 0.2) ,)] struct Mutant { m_torso : f64 , }
}

pub mod m53 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (ground) , link (crank , mass = 1.0 , com = [a / 2.0 , 1e10f64 , 0.0]) , link (coupler , mass = 2.0 , com = [b / 2.0 , 0.0 , 0.0]))] # [statics (link (rocker , mass = 1.5 , com = [c / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = ground , child = crank , axis = z))] # [statics (joint (q2 , revolute , parent = crank , child = coupler , axis = z , xyz = [a , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = ground , child = rocker , axis = z , xyz = [d , 0.0 , 0.0]))] # [statics (frame (coupler_end , link = coupler , xyz = [b , 0.0 , 0.0]) , frame (rocker_end , link = rocker , xyz = [c , 0.0 , 0.0]))] # [statics (closure (loop , frames = [coupler_end , rocker_end] , axes = [x , y]))] struct Mutant { a : f64 , b : f64 , c : f64 , d : f64 , }
}

pub mod m54 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (crate = "renamed_statics")] # [statics (link (base) , link (a , mass = num , com = [lambda , 0.0 , t0]) , link (b , mass = 1.0 , com = [s1 , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = a , axis = y))] # [statics (joint (wrenches , revolute , parent = a , child = b , axis = y , xyz = [c1 , 0.0 , 0.0]))] # [statics (frame (tip , link = b , xyz = [1.0 , 0.0 , 0.0]) , wrench (tip))] # [statics (constraint (z = tip . z - lambda))] struct Mutant { num : f64 , lambda : f64 , t0 : f64 , s1 : f64 , c1 : f64 , }
}

pub mod m55 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.0 , - 1e-200])] # [statics (link (base) , link (rod , mass = 2.0 , com = [0.0 , 0.0 , 0.5]))] # [statics (joint (q , revolute , parent = base , child = rod , axis = y))] # [statics (frame (anchor , link = base , xyz = [0.0 , 0.0 , a]) , frame (eye , link = rod , xyz = [0.0 , 0.0 , b]))] # [statics (spring (balancer , between = [anchor , eye] , stiffness = k , rest_length = l0))] struct Mutant < T > { a : T , b : T , k : T , l0 : T , }
}

pub mod m56 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (wrench (panda_hand_tcp) , constraint (flange_plane = panda_link8 . z - 0.3))] struct Mutant ;
}

pub mod m57 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (thigh , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (shin , mass = 1.0) , joint (x , prismatic , parent = base , child = thigh , axis = x) , joint (knee , revolute , parent = thigh , child = shin , axis = y , xyz = [0.0 , 0.0 , - 0.4]) , frame (toe , link = shin , xyz = [0.1 , 0.0 , - 0.4]) , frame (heel , link = shin , xyz = [- 0.1 , 0.0 , - 0.4]) , contact (toe_floor , frame = toe , plane = [0.0 , 0.0 , 1.0] , offset = - 0.8 , friction = mu) , contact (heel_floor , frame = heel , plane = [0.0 , 0.0 , 1.0] , offset = - 0.8 , friction = 0.4) , contact (rail , frame = shin , plane = [0.0 , 1.0 , 0.0] , bilateral))] struct Mutant { mu : f64 , }
}

pub mod m58 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (mjcf = "tests/robots/mjcf/synthetic/floating_legs.xml")] struct Mutant ;
}

pub mod m59 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (base) , link (upper , mass = 1.0 , com = [0.5 , 0.0 , 0.0]) , link (fore , mass = 0.5 , com = [0.35 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [1.0 , 0.0 , 0.0]))] # [statics (frame (tip , link = fore , xyz = [0.7 , 0.0 , 0.0]) , frame (post , link = base , xyz = [0.2 , 1.1 , 0.0]))] # [statics (spring (gas , between = [tip , post] , force = f))] # [statics (spring (coil , between = [fore , post] , stiffness = k , rest_length = l0))] struct Mutant { f : f64 , k : f64 , l0 : f64 , }
}

pub mod m60 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (mjcf = "tests/robots/mjcf/gymnasium/humanoid.xml")] struct Mutant ;
}

pub mod m61 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/talos_reduced.urdf" , base = floating)] # [statics ()] # [statics (wrench (left_sole_link , right_sole_link , gripper_left_base_link))] struct Mutant ;
}

pub mod m62 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.0 , - g])] # [statics (link (base) , link (rod , mass = m , com = [0.0 , 0.0 , l]))] # [statics (joint (q , revolute , parent = base , child = rod , axis = y))] # [statics (frame (anchor , link = base , xyz = [0.0 , 0.0 , a]) , frame (eye , link = rod , xyz = [0.0 , 0.0 , b]))] # [statics (spring (balancer , between = [anchor , eye] , stiffness = k , rest_length = 0.0))] struct Mutant { m : f64 , l : f64 , g : f64 , a : f64 , b : f64 , k : f64 , }
}

pub mod m63 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (a , mass = 3.0 , com = [0.2 , 0.01 , 0.0]) , link (b , mass = 2.0 , com = [0.15 , 0.0 , - 0.02]))] # [statics (link (c , mass = m3 , com = [l3 / 2.0 , 0.0 , 0.0]))] # [statics (joint (j1 , revolute , parent = base , child = a , axis = y , xyz = [0.0 , 0.0 , 0.3]))] # [statics (joint (j2 , revolute , parent = a , child = b , axis = y , xyz = [0.4 , 0.0 , 0.0]))] # [statics (joint (j3 , revolute , parent = b , child = c , axis = - y , xyz = [0.3 , 0.0 , 0.0] , rpy = [0.0 , 0.3 , 0.0]))] # [statics (frame (tip , link = c , xyz = [l3 , 0.0 , 0.0]) , wrench (tip))] # [statics (constraint (height = tip . z - h , reach = powi (tip . x , 2) + tip . y * tip . y - r * r))] struct Mutant { l3 : f64 , m3 : f64 , h : f64 , r : f64 , }
}

pub mod m64 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/solo12.urdf" , base = floating)] struct Mutant ;
}

pub mod m65 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (slider) , link (bead))] # [statics (joint (x , prismatic , parent = base , child = slider , axis = x))] # [statics (joint (y , prismatic , parent = slider , child = bead , axis = y))] # [statics (constraint (wire = x * x + y * y - r * r))] struct Mutant { m : f64 , g : f64 , r : f64 , }
}

pub mod m66 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (constraint (wall = ee . x - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m67 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics [urdf = "tests/robots/hand.urdf"]] struct Mutant ;
}

pub mod m68 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/talos_reduced.urdf" , base = floating)] # [statics (frames = [left_sole_link , right_sole_link , gripper_left_base_link])] # [statics ()] struct Mutant ;
}

pub mod m69 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/a1.urdf" , base = floating)] struct Mutant ;
}

pub mod m70 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (ground) , link (torso , mass = 10.0 , com = [0.0 , 0.0 , 0.3]))] # [statics (link (left_arm , mass = 2.0 , com = [0.15 , 0.0 , 0.0]) , link (left_fore , mass = 1.0 , com = [0.1 , 0.01 , 0.0]))] # [statics (link (right_arm , mass = 2.0 , com = [0.15 , 0.0 , 0.0]) , link (right_tool , mass = mt , com = [0.0 , 0.0 , 0.05]))] # [statics (joint (waist , revolute , parent = ground , child = torso , axis = z , xyz = [0.0 , 0.0 , 0.8]))] # [statics (joint (left_shoulder , revolute , parent = torso , child = left_arm , axis = x , xyz = [0.0 , 0.2 , 0.5] , rpy = [0.1 , 0.0 , 0.0]))] # [statics (joint (left_elbow , revolute , parent = left_arm , child = left_fore , axis = [0.0 , 1.0 , 1.0] , xyz = [0.3 , 0.0 , 0.0]))] # [statics (joint (right_shoulder , revolute , parent = torso , child = right_arm , axis = - y , xyz = [0.0 , - 0.2 , 0.5]))] # [statics (joint (right_wrist , fixed , parent = right_arm , child = right_tool , xyz = [0.25 , 0.0 , 0.0] , rpy = [0.0 , 1.5707963267948966 , 0.0]))] # [statics (frame (left_tip , link = left_fore , xyz = [0.2 , 0.0 , 0.0]) , frame (right_tip , link = right_tool , xyz = [0.0 , 0.0 , 0.1]))] # [statics (wrench (left_tip , right_tip))] # [statics (constraint (level = left_tip . z - right_tip . z))] struct Mutant { mt : f64 , }
}

pub mod m71 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (base = floating , link (torso , mass = m_torso , com = [0.02 , - 0.01 , 0.15]) , link (thigh_l , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (shin_l , mass = 1.5 , com = [0.0 , 0.01 , - 0.2]) , link (thigh_r , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (arm , mass = 1.0 , com = [0.1 , 0.0 , 0.0]) , joint (hip_l , revolute , parent = torso , child = thigh_l , axis = y , xyz = [0.0 , 0.1 , 0.0]) , joint (knee_l , revolute , parent = thigh_l , child = shin_l , axis = [0.0 , 0.6 , 0.8] , xyz = [0.0 , 0.0 , - 0.4]) , joint (hip_r , revolute , parent = torso , child = thigh_r , axis = x , xyz = [0.0 , - 0.1 , 0.0] , rpy = [0.1 , 0.2 , 0.3]) , joint (shoulder , prismatic , parent = torso , child = arm , axis = z , xyz = [0.1 , 0.0 , 0.3]) , frame (foot_l , link = shin_l , xyz = [0.0 , 0.0 , - 0.4]) , frame (hand , link = arm , xyz = [0.25 , 0.0 , 0.0] , rpy = [0.0 , 0.5 , 0.0]) , wrench (hand , foot_l) , contact (ground , frame = foot_l , plane = [0.0 , 0.0 , 1.0]) , spring (knee_spring , joint = knee_l , stiffness = 30.0 , rest = 0.2) ,)] struct Mutant { m_torso : f64 }
}

pub mod m72 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (form = recursive , gravity = [0.5 , - 1.0 , - 9.81] , link (base) , link (slider , mass = 1.5 , com = [0.1 , 0.0 , 0.05]) , link (arm , mass = 2.0 , com = [0.3 , 0.02 , - 0.01]) , link (bracket , mass = 0.4 , com = [0.0 , 0.05 , 0.0]) , link (forearm , mass = 0.8 , com = [0.2 , 0.0 , 0.0]) , joint (slide , prismatic , parent = base , child = slider , axis = [0.6 , 0.0 , 0.8] , xyz = [0.0 , 0.0 , 0.1]) , joint (shoulder , revolute , parent = slider , child = arm , axis = [0.48 , 0.6 , 0.64] , xyz = [0.1 , 0.0 , 0.2] , rpy = [0.1 , 0.2 , 0.3]) , joint (weld , fixed , parent = arm , child = bracket , xyz = [0.5 , 0.0 , 0.0] , rpy = [0.0 , 1.5707963267948966 , 0.0]) , joint (elbow , revolute , parent = bracket , child = forearm , axis = - y , xyz = [0.0 , 0.1 , 0.0]) , frame (tool , link = forearm , xyz = [0.4 , 0.0 , 0.05] , rpy = [0.3 , - 0.2 , 0.7]) ,)] struct Mutant ;
}

pub mod m73 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_link7 = (m7)))] struct Mutant { m7 : f64 , }
}

pub mod m74 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (wrench (panda_hand_tcp) , constraint (FLANGE_PLANE = panda_link8 . z - 0.3))] struct Mutant ;
}

pub mod m75 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = m_hand))] # [statics ()] struct Mutant { m_hand : f64 , }
}

pub mod m76 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (base) , link (upper , mass = 1.0 , com = [0.5 , 0.0 , 0.0]) , link (fore , mass = 0.5 , com = [0.35 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [1.0 , 0.0 , 0.0]))] # [statics (frame (tip , link = fore , xyz = [0.7 , 0.0 , 0.0]) , frame (post , link = base , xyz = [0.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000022250738585072014 , 1.1 , 0.0]))] # [statics (spring (gas , between = [tip , post] , force = f))] # [statics (spring (coil , between = [fore , post] , stiffness = k , rest_length = l0))] struct Mutant { f : f64 , k : f64 , l0 : f64 , }
}

pub mod m77 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/panda.urdf" ,)] struct Mutant ;
}

pub mod m78 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (crate = "renamed_statics")] # [statics (link (base) , link (a , mass = num , com = [lambda , 0.0 , t0]) , link (b , mass = 1.0 , com = [s1 , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = a , axis = y))] # [statics (joint (wrenches , revolute , parent = a , child = b , axis = y , xyz = [c1 , 0.0 , 0.0]))] # [statics (frame (tip , link = b , xyz = [1.0 , 0.0 , 0.0]) , wrench (tip))] # [statics (constraint (lambda_c = tip . z - (lambda)))] struct Mutant { num : f64 , lambda : f64 , t0 : f64 , s1 : f64 , c1 : f64 , }
}

pub mod m79 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (base) , link (upper , mass = 2.0 , com = [0.5 , 0.0 , 0.0]) , link (fore , mass = 1.0 , com = [0.35 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [1.0 , 0.0 , 0.0]))] # [statics (frame (post , link = base , xyz = [0.0 , a , 0.0]) , frame (tip , link = fore , xyz = [0.7 , 0.0 , 0.0]))] # [statics (spring (elbow , joint = q2 , stiffness = k2 , rest = r2))] # [statics (spring (balancer , between = [post , fore] , stiffness = k1 , rest_length = 0.0))] # [statics (spring (coil , between = [post , tip] , stiffness = 50.0 , rest_length = l0))] # [statics (spring (gas , between = [post , tip] , force = f))] struct Mutant < T > { a : T , k1 : T , k2 : T , r2 : T , l0 : T , f : T , }
}

pub mod m80 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (turret , mass = 4.0 , com = [0.0 , 0.0 , 0.1]) , link (arm , mass = 2.5 , com = [0.2 , 0.0 , 0.0]))] # [statics (link (fore , mass = 1.5 , com = [0.15 , 0.0 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , 0.4]))] # [statics (joint (shoulder , revolute , parent = turret , child = arm , axis = y , xyz = [0.0 , 0.0 , 0.1]))] # [statics (joint (elbow , revolute , parent = arm , child = fore , axis = y , xyz = [0.4 , 0.0 , 0.0]))] # [statics (frame (tip , link = fore , xyz = [0.3 , 0.0 , 0.0]) , wrench (tip))] # [statics (contact (ball , frame = tip , sphere = [cx , 0.1 , 0.2] , radius = r))] # [statics (contact (bowl , frame = tip , sphere = [cx , 0.1 , 0.2] , radius = r , inside))] # [statics (contact (pipe , frame = tip , cylinder = [0.0 , 1.0 , 1.0] , through = [0.5 , 0.0 , 0.3] , radius = 0.1))] # [statics (contact (blob , frame = tip , surface = (x - cx) * (x - cx) + (y - 0.1) * (y - 0.1) + (z - 0.2) * (z - 0.2) - r * r , bilateral))] # [statics (closure (weld , frames = [tip , arm] , axes = [x , z] , align = [y , z]))] # [statics (distance (rod , frames = [tip , turret] , length = 0.5) , coupling (gear , joint = elbow , source = shoulder , ratio = - 2.0 , offset = 0.1))] struct Mutant { cx : f64 , r : f64 , }
}

pub mod m81 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (base = floating)] # [statics (link (torso , mass = 10.0 , com = [0.0 , 0.0 , 0.1]) , link (leg , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]))] # [statics (joint (hip , revolute , parent = torso , child = leg , axis = y))] # [statics (frame (foot , link = leg , xyz = [0.0 , 0.0 , - 0.4]) , wrench (foot))] # [statics (contact (ground , frame = foot , plane = [0.0 , 0.0 , 1.0] , friction = 0.6))] struct Mutant ;
}

pub mod m82 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (a , mass = 3.0 , com = [0.2 , 0.01 , 0.0]) , link (b , mass = 2.0 , com = [0.15 , 0.0 , - 0.02]))] # [statics (link (c , mass = m3 , com = [l3 / 2.0 , 0.0 , 0.0]))] # [statics (joint (j1 , revolute , parent = base , child = a , axis = y , xyz = [0.0 , 0.0 , 0.3]))] # [statics (joint (j2 , revolute , parent = a , child = b , axis = y , xyz = [0.4 , 0.0 , - 100000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000.0]))] # [statics (joint (j3 , revolute , parent = b , child = c , axis = - y , xyz = [0.3 , 0.0 , 0.0] , rpy = [0.0 , 0.3 , 0.0]))] # [statics (frame (tip , link = c , xyz = [l3 , 0.0 , 0.0]) , wrench (tip))] # [statics (constraint (height = tip . z - h , reach = powi (tip . x , 2) + tip . y * tip . y - r * r))] struct Mutant { l3 : f64 , m3 : f64 , h : f64 , r : f64 , }
}

pub mod m83 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = 0.0000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001))] # [statics (wrench (panda_hand_tcp) , constraint (flange_height = panda_link8 . z - 0.3))] struct Mutant { m_hand : f64 , }
}

pub mod m84 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/solo12.urdf" ,)] struct Mutant ;
}

pub mod m85 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] struct Mutant ;
}

pub mod m86 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (l1_link , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (l2_link , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]) , link (l3_link , mass = m3 , com = [l3 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = l1_link , axis = z))] # [statics (joint (q2 , revolute , parent = l1_link , child = l2_link , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = l2_link , child = l3_link , axis = z , xyz = [l2 , 0.0 , 0.0]))] # [statics (frame (tip , link = l3_link , xyz = [l3 , 0.0 , 0.0]))] # [statics (contact (wrist_on_wall , frame = l3_link , plane = [- 1.0 , 0.0 , 0.0] , offset = - xw) , contact (tip_on_floor , frame = tip , plane = [0.0 , 1.0 , 0.0] , offset = yf))] pub struct Mutant { # [doc = " Link 1 length, m."] pub l1 : f64 , # [doc = " Link 2 length, m."] pub l2 : f64 , # [doc = " Link 3 length, m."] pub l3 : f64 , # [doc = " Link 1 mass, kg."] pub m1 : f64 , # [doc = " Link 2 mass, kg."] pub m2 : f64 , # [doc = " Link 3 mass, kg."] pub m3 : f64 , # [doc = " Gravitational acceleration, m/s²."] pub g : f64 , # [doc = " Wall position, m."] pub xw : f64 , # [doc = " Floor height, m."] pub yf : f64 , }
}

pub mod m87 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]))] # [statics (constraint (rail = ee . y - h))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , h : f64 , }
}

pub mod m88 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (frame (probe , link = panda_hand_tcp , xyz = [0.0 , 0.0 , 0.1] , rpy = [0.0 , 0.0 , 0.5]))] # [statics (wrench (panda_hand_tcp) , constraint (flange_plane = panda_link8 . z - 0.3))] struct Mutant ;
}

pub mod m89 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda_nomimic.urdf")] struct Mutant ;
}

pub mod m90 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/panda.urdf" , form = straight)] struct Mutant ;
}

pub mod m91 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [(l2) , 0.0 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m92 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , - 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , }
}

pub mod m93 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (body , mass = 3.0 , com = [0.3 , 0.2 , 0.1]) , link (tail , mass = 0.5 , com = [0.3 , 0.0 , 0.0]) , joint (free , floating , child = body) , joint (wag , revolute , parent = body , child = tail , axis = z) ,)] struct Mutant ;
}

pub mod m94 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (turret , mass = 4.0 , com = [0.0 , 0.0 , 0.1]) , link (arm , mass = 2.5 , com = [0.2 , 0.0 , 0.0]))] # [statics (link (fore , mass = 1.5 , com = [0.15 , 0.0 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , 0.4]))] # [statics (joint (shoulder , revolute , parent = turret , child = arm , axis = y , xyz = [0.0 , 0.0 , 0.1]))] # [statics (joint (elbow , revolute , parent = arm , child = fore , axis = y , xyz = [0.4 , 0.0 , 0.0]))] # [statics (frame (tip , link = fore , xyz = [0.3 , 0.0 , 0.0]) , wrench ())] # [statics (contact (ball , frame = tip , sphere = [cx , 0.1 , 0.2] , radius = r))] # [statics (contact (bowl , frame = tip , sphere = [cx , 0.1 , 0.2] , radius = r , inside))] # [statics (contact (pipe , frame = tip , cylinder = [0.0 , 1.0 , 1.0] , through = [0.5 , 0.0 , 0.3] , radius = 0.1))] # [statics (contact (blob , frame = tip , surface = (x - cx) * (x - cx) + (y - 0.1) * (y - 0.1) + (z - 0.2) * (z - 0.2) - r * r , bilateral))] # [statics (closure (weld , frames = [tip , arm] , axes = [x , z] , align = [y , z]))] # [statics (distance (rod , frames = [tip , turret] , length = 0.5) , coupling (gear , joint = elbow , source = shoulder , ratio = - 2.0 , offset = 0.1))] struct Mutant { cx : f64 , r : f64 , }
}

pub mod m95 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , (0.0)])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (tip , link = bob , xyz = [l , 0.0 , 0.0]))] # [statics (constraint (rail = tip . x - x0))] struct Mutant { l : f64 , m : f64 , g : f64 , x0 : f64 }
}

pub mod m96 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (form = recursive , gravity = [0.5 , - - 1.0 , - 9.81] , link (base) , link (slider , mass = 1.5 , com = [0.1 , 0.0 , 0.05]) , link (arm , mass = 2.0 , com = [0.3 , 0.02 , - 0.01]) , link (bracket , mass = 0.4 , com = [0.0 , 0.05 , 0.0]) , link (forearm , mass = 0.8 , com = [0.2 , 0.0 , 0.0]) , joint (slide , prismatic , parent = base , child = slider , axis = [0.6 , 0.0 , 0.8] , xyz = [0.0 , 0.0 , 0.1]) , joint (shoulder , revolute , parent = slider , child = arm , axis = [0.48 , 0.6 , 0.64] , xyz = [0.1 , 0.0 , 0.2] , rpy = [0.1 , 0.2 , 0.3]) , joint (weld , fixed , parent = arm , child = bracket , xyz = [0.5 , 0.0 , 0.0] , rpy = [0.0 , 1.5707963267948966 , 0.0]) , joint (elbow , revolute , parent = bracket , child = forearm , axis = - y , xyz = [0.0 , 0.1 , 0.0]) , frame (tool , link = forearm , xyz = [0.4 , 0.0 , 0.05] , rpy = [0.3 , - 0.2 , 0.7]) ,)] struct Mutant ;
}

pub mod m97 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.0 , - g])] # [statics (link (base) , link (rod , mass = m , com = [0.0 , 0.0 , l]))] # [statics (joint (q , revolute , parent = base , child = rod , axis = y))] # [statics (spring (torsion , joint = q , stiffness = k , rest = q0))] struct Mutant { m : f64 , l : f64 , g : f64 , k : f64 , q0 : f64 , }
}

pub mod m98 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/drone_arm.urdf")] struct Mutant ;
}

pub mod m99 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/bolt.urdf")] struct Mutant ;
}

pub mod m100 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.0 , - g])] # [statics (link (base) , link (turret , mass = 4.0 , com = [0.0 , 0.0 , 0.1]) , link (arm , mass = 2.5 , com = [0.2 , 0.0 , 0.0]))] # [statics (link (slider , mass = ms , com = [0.05 , 0.02 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , h]))] # [statics (joint (pitch , revolute , parent = turret , child = arm , axis = y , xyz = [0.1 , 0.0 , 0.2] , rpy = [1.5f32 , 0.0 , 0.0]))] # [statics (joint (extend , prismatic , parent = arm , child = slider , axis = x , xyz = [0.3 , 0.0 , 0.0] , rpy = [0.0 , 0.0 , 0.4]))] # [statics (frame (tool , link = slider , xyz = [0.1 , 0.0 , 0.05] , rpy = [0.1 , 0.2 , 0.3]) , wrench (tool , arm))] # [statics (constraint (table = tool . z - 0.1 , coupling = pitch - 0.5 * yaw + extend * extend))] struct Mutant { h : f64 , ms : f64 , g : f64 , }
}

pub mod m101 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (wrench (panda_hand_tcp) , constraint ())] struct Mutant ;
}

pub mod m102 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (base) , link (upper , mass = 1.0 , com = [0.5 , 0.0 , 0.0]) , link (fore , mass = 0.5 , com = [0.35 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [1.0 - 1.0 , 0.0 , 0.0]))] # [statics (frame (tip , link = fore , xyz = [0.7 , 0.0 , 0.0]) , frame (post , link = base , xyz = [0.2 , 1.1 , 0.0]))] # [statics (spring (gas , between = [tip , post] , force = f))] # [statics (spring (coil , between = [fore , post] , stiffness = k , rest_length = l0))] struct Mutant { f : f64 , k : f64 , l0 : f64 , }
}

pub mod m103 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/a1.urdf" , base = floating)] # [statics (frames = [FR_foot , FL_foot , RR_foot , RL_foot])] # [statics (wrench (FR_foot , FL_foot , RR_foot , RL_foot))] struct Mutant ;
}

pub mod m104 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [(l2) , 0.0 , 0.0]))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , }
}

pub mod m105 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [(0.0) , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m106 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (crate = "renamed_statics" , gravity = [0.0 , 1e-200 - 9.81 , 0.0])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] struct Mutant { l : f64 , m : f64 , }
}

pub mod m107 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/mixed_joints.urdf")] struct Mutant ;
}

pub mod m108 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (turret , mass = 4.0 * m , com = [0.0 , 0.0 , 0.1 * (s)]) , link (arm , mass = 2.5 * m , com = [0.2 * s , 0.01 * s , 0.0]))] # [statics (link (fore , mass = 1.5 * m , com = [0.15 * s , 0.0 , 0.02 * s]) , link (slider , mass = 0.5 * m , com = [0.05 * s , 0.0 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , 0.4 * s]))] # [statics (joint (pitch , revolute , parent = turret , child = arm , axis = y , xyz = [0.05 * s , 0.0 , 0.1 * s] , rpy = [0.3 , 0.0 , 0.0]))] # [statics (joint (elbow , revolute , parent = arm , child = fore , axis = [0.0 , 1.0 , 1.0] , xyz = [0.4 * s , 0.0 , 0.0]))] # [statics (joint (extend , prismatic , parent = fore , child = slider , axis = x , xyz = [0.3 * s , 0.0 , 0.0] , rpy = [0.0 , 0.2 , 0.1]))] # [statics (frame (tip , link = slider , xyz = [0.1 * s , 0.0 , 0.0]) , wrench (tip))] # [statics (constraint (table = tip . z - 0.1 * s))] struct Mutant { s : f64 , m : f64 , }
}

pub mod m109 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (thigh , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (shin , mass = 1.0) , joint (x , prismatic , parent = base , child = thigh , axis = x) , joint (knee , revolute , parent = thigh , child = shin , axis = y , xyz = [0.0 , 0.0 , - 0.4]) , frame (toe , link = shin , xyz = [0.1 , 0.0 , - 0.4]) , frame (heel , link = shin , xyz = [- 0.1 , 0.0 , - 0.4]) , contact (toe_floor , frame = toe , plane = [0.0 , 0.0 , 1.0] , offset = - 0.8 , friction = mu) , contact (heel_floor , frame = heel , plane = [0.0 , 0.0 , 1.0] , offset = - 0.8 , friction = 0.4) , contact (rail , frame = shin , plane = [0.0 , 1.0 , 0.0] , bilateral) ,)] struct Mutant { mu : f64 }
}

pub mod m110 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 1_000.5])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m111 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.0 , - g])] # [statics (link (base) , link (rod , mass = m , com = [0.0 , 0.0 , l]))] # [statics (joint (q , revolute , parent = base , child = rod , axis = y))] # [statics (spring (torsion , joint = q , stiffness = k , rest = 0.0))] struct Mutant { m : f64 , l : f64 , g : f64 , k : f64 , }
}

pub mod m112 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (bob , mass = m , com = [l , (((1.0))) , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (tip , link = bob , xyz = [l , 0.0 , 0.0]))] # [statics (constraint (rail = tip . x - x0))] struct Mutant { l : f64 , m : f64 , g : f64 , x0 : f64 }
}

pub mod m113 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (turret , mass = 4.0 , com = [0.0 , 0.0 , 0.1]) , link (arm , mass = 2.5 , com = [0.2 , 0.0 , 0.0]))] # [statics (link (fore , mass = 1.5 , com = [0.15 , 0.0 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , 0.4]))] # [statics (joint (shoulder , revolute , parent = turret , child = arm , axis = y , xyz = [0.0 , 0.0 , 0.1]))] # [statics (joint (elbow , revolute , parent = arm , child = fore , axis = y , xyz = [0.4 , 0.0 , 0.0]))] # [statics (frame (tip , link = fore , xyz = [0.3 , 0.0 , 0.0]) , wrench (tip))] # [statics (contact (ball , frame = tip , sphere = [cx , 0.1 , 0.2] , radius = r))] # [statics (contact (bowl , frame = tip , sphere = [cx , 0.1 , 0.2] , radius = r , inside))] # [statics (contact (pipe , frame = tip , cylinder = [0.0 , 1.0 , 1.0] , through = [0.5 , 0.0 , 0.3] , radius = 0.1))] # [statics (contact (blob , frame = tip , surface = (x - cx) * (x - cx) + (y - 0.1) * (y - 0.1) + (z - 0.2) * (z - 0.2) - r * r , bilateral))] # [statics (closure (weld , frames = [tip , arm] , axes = [x , z] , align = [y , z]))] # [statics (distance (rod , frames = [tip , turret] , length = 0.5) , coupling (gear , joint = elbow , source = shoulder , ratio = - 2.0 , offset = 0.1))] struct Mutant { cx : f64 , r : f64 }
}

pub mod m114 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , form = recursive)] struct Mutant ;
}

pub mod m115 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/g1_29dof_rev_1_0.urdf" ,)] struct Mutant ;
}

pub mod m116 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.0 , - 3.141592653589793])] # [statics (link (base) , link (rod , mass = 2.0 , com = [0.0 , 0.0 , 0.5]))] # [statics (joint (q , revolute , parent = base , child = rod , axis = y))] # [statics (frame (anchor , link = base , xyz = [0.0 , - 1.0 , a]) , frame (eye , link = rod , xyz = [0.0 , 0.0 , b]))] # [statics (spring (balancer , between = [anchor , eye] , stiffness = k , rest_length = l0))] struct Mutant < T > { a : T , b : T , k : T , l0 : T , }
}

pub mod m117 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (turret , mass = 4.0 * m , com = [0.0 , 0.0 , 0.1 * s]) , link (arm , mass = 2.5 * m , com = [0.2 * s , 0.01 * s , 0.0]))] # [statics (link (fore , mass = 1.5 * m , com = [0.15 * s , 0.0 , 0.02 * s]) , link (slider , mass = 0.5 * m , com = [0.05 * s , 0.0 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , 0.4 * s]))] # [statics (joint (pitch , revolute , parent = turret , child = arm , axis = y , xyz = [0.05 * s , 0.0 , 0.1 * s] , rpy = [0.3 , 0.0 , 0.0]))] # [statics (joint (elbow , revolute , parent = arm , child = fore , axis = [0.0 , 1.0 , 1.0] , xyz = [0.4 * s , 0.0 , 0.0]))] # [statics (joint (extend , prismatic , parent = fore , child = slider , axis = x , xyz = [0.3 * s , 0.0 , 0.0] , rpy = [0.0 , 0.2 , 0.1]))] # [statics (frame (tip , link = slider , xyz = [0.1 * s , 0.0 , 0.0]) , wrench (tip))] # [statics (constraint (table = tip . z - 0.1 * s))] struct Mutant { s : f64 , m : f64 , }
}

pub mod m118 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = m_hand))] # [statics (wrench () , constraint (flange_height = panda_link8 . z - 0.3))] struct Mutant { m_hand : f64 , }
}

pub mod m119 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (ground) , link (l1 , mass = 1.0 , com = [0.2 , 0.0 , 0.0]) , link (l2 , mass = 1.0 , com = [0.25 , 0.0 , 0.0]))] # [statics (link (r1 , mass = 1.0 , com = [0.2 , 0.0 , 0.0]) , link (r2 , mass = 1.0 , com = [0.25 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = ground , child = l1 , axis = z))] # [statics (joint (q2 , revolute , parent = l1 , child = l2 , axis = z , xyz = [0.4 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = ground , child = r1 , axis = z , xyz = [d , 0.0 , 0.0]))] # [statics (joint (q4 , revolute , parent = r1 , child = r2 , axis = z , xyz = [0.4 , 0.0 , 0.0]))] # [statics (frame (left_end , link = l2 , xyz = [0.5 , 0.0 , 0.0]) , frame (right_end , link = r2 , xyz = [0.5 , 0.0 , 0.0]) , wrench (left_end))] # [statics (closure (tip , frames = [left_end , right_end] , axes = [x , y]))] struct Mutant { d : f64 , }
}

pub mod m120 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0) , contact (wall_again , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m121 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (constraint (wall = ee . x - 1e308))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 }
}

pub mod m122 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (form = recursive , gravity = [0.5 , - 1.0 , - 9.81] , link (base) , link (slider , mass = 1.5 , com = [0.1 , 0.0 , 0.05]) , link (arm , mass = 2.0 , com = [0.3 , 0.02 , - 0]) , link (bracket , mass = 0.4 , com = [0.0 , 0.05 , 0.0]) , link (forearm , mass = 0.8 , com = [0.2 , 0.0 , 0.0]) , joint (slide , prismatic , parent = base , child = slider , axis = [0.6 , 0.0 , 0.8] , xyz = [0.0 , 0.0 , 0.1]) , joint (shoulder , revolute , parent = slider , child = arm , axis = [0.48 , 0.6 , 0.64] , xyz = [0.1 , 0.0 , 0.2] , rpy = [0.1 , 0.2 , 0.3]) , joint (weld , fixed , parent = arm , child = bracket , xyz = [0.5 , 0.0 , 0.0] , rpy = [0.0 , 1.5707963267948966 , 0.0]) , joint (elbow , revolute , parent = bracket , child = forearm , axis = - y , xyz = [0.0 , 0.1 , 0.0]) , frame (tool , link = forearm , xyz = [0.4 , 0.0 , 0.05] , rpy = [0.3 , - 0.2 , 0.7]) ,)] struct Mutant ;
}

pub mod m123 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics ()] # [statics (link (torso , mass = 10.0 , com = [0.0 , 0.0 , 0.1]) , link (leg , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]))] # [statics (joint (hip , revolute , parent = torso , child = leg , axis = y))] # [statics (frame (foot , link = leg , xyz = [0.0 , 0.0 , - 0.4]) , wrench (foot))] # [statics (contact (ground , frame = foot , plane = [0.0 , 0.0 , 1.0] , friction = 0.6))] struct Mutant ;
}

pub mod m124 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (base = floating)] # [statics (link (torso , mass = 10.0 , com = [0.0 , 0.0 , 0.1]) , link (leg , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]))] # [statics (joint (hi , revolute , parent = torso , child = leg , axis = y))] # [statics (frame (foot , link = leg , xyz = [0.0 , 0.0 , - 0.4]) , wrench (foot))] # [statics (contact (ground , frame = foot , plane = [0.0 , 0.0 , 1.0] , friction = 0.6))] struct Mutant ;
}

pub mod m125 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (mjcf = "tests/robots/mjcf/gymnasium/ant.xml")] struct Mutant ;
}

pub mod m126 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.0 , - g])] # [statics (link (base) , link (turret , mass = 4.0 , com = [0.0 , 0.0 , 0.1]) , link (arm , mass = 2.5 , com = [0.2 , 0.0 , 0.0]))] # [statics (link (slider , mass = ms , com = [0.05 , 0.02 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , h]))] # [statics (joint (pitch , revolute , parent = turret , child = arm , axis = y , xyz = [0.1 , 0.0 , 0.2] , rpy = [0.2 , - 1.5 , 0.0]))] # [statics (joint (extend , prismatic , parent = arm , child = slider , axis = x , xyz = [0.3 , 0.0 , 0.0] , rpy = [0.0 , 0.0 , 0.4]))] # [statics (frame (tool , link = slider , xyz = [0.1 , 0.0 , 0.05] , rpy = [0.1 , 0.2 , 0.3]) , wrench (tool , arm))] # [statics (constraint (table = tool . z - 0.1 , coupling = pitch - 0.5 * yaw + extend * extend))] struct Mutant { h : f64 , ms : f64 , g : f64 , }
}

pub mod m127 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/torso_two_arms.urdf" , gravity = [(0.0) , - 9.81 , 0.0])] struct Mutant ;
}

pub mod m128 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = m_hand , panda_link7 = m7))] struct Mutant { m_hand : f64 , m7 : f64 }
}

pub mod m129 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (ground) , link (l1 , mass = 1.0 , com = [0.2 , 0.0 , 0.0]) , link (l2 , mass = 1.0 , com = [0.25 , 0.0 , 0.0]))] # [statics (link (r1 , mass = 1.0 , com = [0.2 , 0.0 , 0.0]) , link (r2 , mass = 1.0 , com = [0.25 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = ground , child = l1 , axis = z))] # [statics (joint (q2 , revolute , parent = l1 , child = l2 , axis = z , xyz = [0.4 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = ground , child = r1 , axis = z , xyz = [d , 0.0 , 0.0]))] # [statics (joint (q4 , revolute , parent = r1 , child = r2 , axis = z , xyz = [0.4 , (0.0) , 0.0]))] # [statics (frame (left_end , link = l2 , xyz = [0.5 , 0.0 , 0.0]) , frame (right_end , link = r2 , xyz = [0.5 , 0.0 , 0.0]) , wrench (left_end))] # [statics (closure (tip , frames = [left_end , right_end] , axes = [x , y]))] struct Mutant { d : f64 , }
}

pub mod m130 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (turret , mass = 4.0 * m , com = [0.0 , 0.0 , 0.1 * s]) , link (arm , mass = 2.5 * m , com = [0.2 * s , 0.01 * s , 0.0]))] # [statics (link (fore , mass = 1.5 * m , com = [0.15 * s , 0.0 , 0.02 * s]) , link (slider , mass = 0.5 * m , com = [0.05 * s , 0.0 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , 0.4 * s]))] # [statics (joint (pitch , revolute , parent = turret , child = arm , axis = y , xyz = [0.05 * s , 0.0 , 0.1 * s] , rpy = [0.3 , 0.0 , 0.0]))] # [statics (joint (elbow , revolute , parent = arm , child = fore , axis = [0.0 , 1.0 , 1.0] , xyz = [0.4 * s , 0.0 , 0.0]))] # [statics (joint (extend , prismatic , parent = fore , child = slider , axis = x , xyz = [0.3 * s , 0.0 , 0.0] , rpy = [0.0 , 0.2 , 0.1]))] # [statics (frame (tip , link = slider , xyz = [0.1 * s , 0.0 , 0.0]) , wrench (tip))] # [statics (constraint (table = tip . z - 2147483648 * s))] struct Mutant { s : f64 , m : f64 , }
}

pub mod m131 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , - 100000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000.0]))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , }
}

pub mod m132 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 179769313486231570000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]))] # [statics (constraint (rail = ee . y - h))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , h : f64 , }
}

pub mod m133 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (thigh , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (shin , mass = 1.0) , joint (x , prismatic , parent = base , child = thigh , axis = x) , joint (knee , revolute , parent = thigh , child = shin , axis = y , xyz = [0.0 , 0.0 , - 0.4]) , frame (toe , link = shin , xyz = [0.1 , 0.0 , - 0.4]) , frame (heel , link = shin , xyz = [- 0.1 , 0.0 , - 0.4]) , contact (toe_floor , frame = toe , plane = [0.0 , 0.0 , 1.0] , offset = - 1.7976931348623157e308 , friction = mu) , contact (heel_floor , frame = heel , plane = [0.0 , 0.0 , 1.0] , offset = - 0.8 , friction = 0.4) , contact (rail , frame = shin , plane = [0.0 , 1.0 , 0.0] , bilateral) ,)] struct Mutant { mu : f64 , }
}

pub mod m134 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]))] # [statics (constraint (rail = ee . y - h))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , h : f64 , }
}

pub mod m135 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (l1_link , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (l2_link , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]) , link (l3_link , mass = m3 , com = [l3 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = l1_link , axis = z))] # [statics (joint (q2 , revolute , parent = l1_link , child = l2_link , axis = z , xyz = [179769313486231570000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000.0 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = l2_link , child = l3_link , axis = z , xyz = [l2 , 0.0 , 0.0]))] # [statics (frame (tip , link = l3_link , xyz = [l3 , 0.0 , 0.0]))] # [statics (contact (wrist_on_wall , frame = l3_link , plane = [- 1.0 , 0.0 , 0.0] , offset = - xw) , contact (tip_on_floor , frame = tip , plane = [0.0 , 1.0 , 0.0] , offset = yf))] pub struct Mutant { # [doc = " Link 1 length, m."] pub l1 : f64 , # [doc = " Link 2 length, m."] pub l2 : f64 , # [doc = " Link 3 length, m."] pub l3 : f64 , # [doc = " Link 1 mass, kg."] pub m1 : f64 , # [doc = " Link 2 mass, kg."] pub m2 : f64 , # [doc = " Link 3 mass, kg."] pub m3 : f64 , # [doc = " Gravitational acceleration, m/s²."] pub g : f64 , # [doc = " Wall position, m."] pub xw : f64 , # [doc = " Floor height, m."] pub yf : f64 , }
}

pub mod m136 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (thigh , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (shin , mass = 0.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000022250738585072014) , joint (x , prismatic , parent = base , child = thigh , axis = x) , joint (knee , revolute , parent = thigh , child = shin , axis = y , xyz = [0.0 , 0.0 , - 0.4]) , frame (toe , link = shin , xyz = [0.1 , 0.0 , - 0.4]) , frame (heel , link = shin , xyz = [- 0.1 , 0.0 , - 0.4]) , contact (toe_floor , frame = toe , plane = [0.0 , 0.0 , 1.0] , offset = - 0.8 , friction = mu) , contact (heel_floor , frame = heel , plane = [0.0 , 0.0 , 1.0] , offset = - 0.8 , friction = 0.4) , contact (rail , frame = shin , plane = [0.0 , 1.0 , 0.0] , bilateral) ,)] struct Mutant { mu : f64 , }
}

pub mod m137 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 1e-12 , 0.0])] # [statics (link (base) , link (upper , mass = 1.0 , com = [0.5 , 0.0 , 0.0]) , link (fore , mass = 0.5 , com = [0.35 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [1.0 , 0.0 , 0.0]))] # [statics (frame (tip , link = fore , xyz = [0.7 , 0.0 , 0.0]) , frame (post , link = base , xyz = [0.2 , 1.1 , 0.0]))] # [statics (spring (gas , between = [tip , post] , force = f))] # [statics (spring (coil , between = [fore , post] , stiffness = k , rest_length = l0))] struct Mutant { f : f64 , k : f64 , l0 : f64 , }
}

pub mod m138 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (ground) , link (torso , mass = 10.0 , com = [0.0 , 0.0 , 0.3]))] # [statics (link (left_arm , mass = 2.0 , com = [0.15 , 0.0 , 0.0]) , link (left_fore , mass = 1.0 , com = [0.1 , 0.01 , 0.0]))] # [statics (link (right_arm , mass = 2.0 , com = [0.15 , 0.0 , 0.0]) , link (right_tool , mass = mt , com = [0.0 , 0.0 , 0.05]))] # [statics (joint (waist , revolute , parent = ground , child = torso , axis = z , xyz = [0.0 , 0.0 , 0.8]))] # [statics (joint (left_shoulder , revolute , parent = torso , child = left_arm , axis = x , xyz = [0.0 , 0.2 , 0.5] , rpy = [0.1 , 0.0 , 0.0]))] # [statics (joint (left_elbow , revolute , parent = left_arm , child = left_fore , axis = [0.0 , 1.0 , 1.0] , xyz = [0.3 , 0.0 , 0.0]))] # [statics (joint (right_shoulder , revolute , parent = torso , child = right_arm , axis = - y , xyz = [0.0 , - 0.2 , 0.5]))] # [statics (joint (right_wrist , fixed , parent = right_arm , child = right_tool , xyz = [0.25 , 2 , 0.0] , rpy = [0.0 , 1.5707963267948966 , 0.0]))] # [statics (frame (left_tip , link = left_fore , xyz = [0.2 , 0.0 , 0.0]) , frame (right_tip , link = right_tool , xyz = [0.0 , 0.0 , 0.1]))] # [statics (wrench (left_tip , right_tip))] # [statics (constraint (level = left_tip . z - right_tip . z))] struct Mutant { mt : f64 , }
}

pub mod m139 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.0 , - 9.81])] # [statics (link (base) , link (rod , mass = 2.0 , com = [0.0 , 0.0 , 0.5]))] # [statics (joint (q , revolute , parent = base , child = rod , axis = y))] # [statics (frame (anchor , link = base , xyz = [0.0 , 0.0 , a]) , frame (eye , link = rod , xyz = [0.0 , 0.0 , b]))] # [statics (spring (balancer , between = [anchor , eye] , stiffness = k , rest_length = l0))] struct Mutant < T > { a : T , b : T , k : T , l0 : T , }
}

pub mod m140 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics [urdf = "tests/robots/corpus/panda.urdf"]] struct Mutant ;
}

pub mod m141 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] struct Mutant { l : f64 , m : f64 , g : f64 }
}

pub mod m142 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (turret , mass = 4.0 , com = [0.0 , 0.0 , 0.1]) , link (arm , mass = 2.5 , com = [0.2 , 0.0 , 0.0]))] # [statics (link (fore , mass = 1.5 , com = [0.15 , 0.0 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , 0.4]))] # [statics (joint (shoulder , revolute , parent = turret , child = arm , axis = y , xyz = [0.0 , 0.0 , 0.1]))] # [statics (joint (elbow , revolute , parent = arm , child = fore , axis = y , xyz = [0.4 , 0.0 , 0.0]))] # [statics (frame (tip , link = fore , xyz = [0.3 , 0.0 , 0.0]) , wrench (tip))] # [statics (contact (ball , frame = tip , sphere = [cx , 0.1 , 0.2] , radius = r))] # [statics (contact (bowl , frame = tip , sphere = [cx , 0.1 , 0.2] , radius = r , inside))] # [statics (contact (pipe , frame = tip , cylinder = [0.0 , 1.0 , 1.0] , through = [0.5 , 0.0 , 0.3] , radius = 0.1))] # [statics (contact (blob , frame = tip , surface = (x - cx) * (x - cx) + (y - 0.1) * (y - 0.1) + (z - 0.2) * (z - 0.2) - r * r , bilateral))] # [statics (closure (weld , frames = [tip , arm] , axes = [x ,] , align = [y , z]))] # [statics (distance (rod , frames = [tip , turret] , length = 0.5) , coupling (gear , joint = elbow , source = shoulder , ratio = - 2.0 , offset = 0.1))] struct Mutant { cx : f64 , r : f64 , }
}

pub mod m143 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m144 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (base = floating , link (torso , mass = m_torso , com = [0.02 , - 0.01 , 0.15]) , link (thigh_l , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (shin_l , mass = 1.5 , com = [0.0 , 0.01 , - 0.2]) , link (thigh_r , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (arm , mass = 1.0 , com = [0.1 , 0.0 , 0.0]) , joint (hip_l , revolute , parent = torso , child = thigh_l , axis = y , xyz = [0.0 , 0.1 , 0.0]) , joint (knee_l , revolute , parent = thigh_l , child = shin_l , axis = [0.0 , 0.6 , 0.8] , xyz = [0.0 , 0.0 , - 0.4]) , joint (hip_r , revolute , parent = torso , child = thigh_r , axis = x , xyz = [0.0 , - 0.1 , 0.0] , rpy = [0.1 , 0.2 , 0.3]) , joint (shoulder , prismatic , parent = torso , child = arm , axis = z ,) , frame (foot_l , link = shin_l , xyz = [0.0 , 0.0 , - 0.4]) , frame (hand , link = arm , xyz = [0.25 , 0.0 , 0.0] , rpy = [0.0 , 0.5 , 0.0]) , wrench (hand , foot_l) , contact (ground , frame = foot_l , plane = [0.0 , 0.0 , 1.0]) , spring (knee_spring , joint = knee_l , stiffness = 30.0 , rest = 0.2) ,)] struct Mutant { m_torso : f64 , }
}

pub mod m145 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (Q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (constraint (wall = ee . x - x0))] struct Mutant < T > { l1 : T , l2 : T , m1 : T , m2 : T , g : T , x0 : T , }
}

pub mod m146 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (ground) , link (l1 , mass = 1.0 , com = [0.2 , 0.0 , 0.0]) , link (l2 , mass = 1.0 , com = [0.25 , 0.0 , 0.0]))] # [statics (link (r1 , mass = 1.0 , com = [0.2 , 0.0 , 0.0]) , link (r2 , mass = 1.0 , com = [0.25 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = ground , child = l1 , axis = z))] # [statics (joint (q2 , revolute , parent = l1 , child = l2 , axis = z , xyz = [0.4 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = ground , child = r1 , axis = z , xyz = [d , 0.0 , 0.0]))] # [statics (joint (q4 , revolute , parent = r1 , child = r2 , axis = z , xyz = [0.4 , 0.0 , 0.0]))] # [statics (frame (left_end , link = l2 , xyz = [0.5 , 0.0 , 0.0]) , frame (right_end , link = r2 , xyz = [0.5 , 179769313486231570000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000.0 , 0.0]) , wrench (left_end))] # [statics (closure (tip , frames = [left_end , right_end] , axes = [x , y]))] struct Mutant { d : f64 , }
}

pub mod m147 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (thigh , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (shin , mass = 1.0) , joint (x , prismatic , parent = base , child = thigh , axis = x) , joint (knee , revolute , parent = thigh , child = shin , axis = y , xyz = [0.0 , 0.0 , - 0.4]) , frame (toe , link = shin , xyz = [0.1 , 0.0 , - 0.4]) , frame (heel , link = shin , xyz = [- 0.1 , 0.0 , - 0.4]) , contact (toe_floor , frame = toe , plane = [0.0 , 0.0 , 1.0] , offset = - 0.8 , friction = mu) , contact (heel_floor , frame = heel , plane = [0.0 , (0.0) , 1.0] , offset = - 0.8 , friction = 0.4) , contact (rail , frame = shin , plane = [0.0 , 1.0 , 0.0] , bilateral) ,)] struct Mutant { mu : f64 , }
}

pub mod m148 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (slider) , link (bead , mass = m))] # [statics (joint (x , prismatic , parent = base , child = slider , axis = x))] # [statics (joint (y , prismatic , parent = slider , child = bead , axis = y))] # [statics (constraint (wire = x * x + y * y - r * r))] struct Mutant { m : f64 , g : f64 , r : f64 , }
}

pub mod m149 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000022250738585072014])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (tip , link = bob , xyz = [l , 0.0 , 0.0]))] # [statics (constraint (rail = tip . x - x0))] struct Mutant { l : f64 , m : f64 , g : f64 , x0 : f64 , }
}

pub mod m150 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 1.5707963267948966])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (tip , link = bob , xyz = [l , 0.0 , 0.0]))] # [statics (constraint (rail = tip . x - x0))] struct Mutant { l : f64 , m : f64 , g : f64 , x0 : f64 , }
}

pub mod m151 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/torso_two_arms.urdf" , gravity = [0.0 , - 9.81 , - 0.0])] struct Mutant ;
}

pub mod m152 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (distance , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , }
}

pub mod m153 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (ground) , link (crank , mass = 1.0 , com = [a / 2.0 , 0.0 , 0.0]) , link (coupler , mass = 2.0 , com = [b / 2.0 , 0.0 , 0.0]))] # [statics (link (rocker , mass = 1.5 , com = [c / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = ground , child = crank , axis = z))] # [statics (joint (q2 , revolute , parent = crank , child = coupler , axis = z , xyz = [a , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = ground , child = rocker , axis = z , xyz = [0.0 , 0.0 , d]))] # [statics (frame (coupler_end , link = coupler , xyz = [b , 0.0 , 0.0]) , frame (rocker_end , link = rocker , xyz = [c , 0.0 , 0.0]))] # [statics (closure (loop , frames = [coupler_end , rocker_end] , axes = [x , y]))] struct Mutant { a : f64 , b : f64 , c : f64 , d : f64 , }
}

pub mod m154 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]) , link (crank , mass = mc , com = [r / 2.0 , 0.0 , 0.0]) , link (coupler , mass = mp , com = [l1 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = base , child = crank , axis = z))] # [statics (joint (q4 , revolute , parent = crank , child = coupler , axis = z , xyz = [r , 0.0 , 0.0]))] # [statics (frame (coupler_end , link = coupler , xyz = [l1 , 0.0 , 0.0]) , frame (fore_pin , link = fore , xyz = [r , 0.0 , 0.0]) , frame (anchor1 , link = base , xyz = [0.0 , a1 , 0.0]) , frame (anchor2 , link = base , xyz = [0.0 , a2 , 0.0]) , frame (eye1 , link = upper , xyz = [b1 , 0.0 , 0.0]) , frame (eye2 , link = crank , xyz = [b2 , 0.0 , 0.0]))] # [statics (closure (parallelogram , frames = [coupler_end , fore_pin] , axes = [x , y]))] # [statics (spring (upper_spring , between = [anchor1 , eye1] , stiffness = k1 , rest_length = 0.0))] # [statics ()] pub struct Mutant { pub l1 : f64 , pub l2 : f64 , pub r : f64 , pub m1 : f64 , pub m2 : f64 , pub mc : f64 , pub mp : f64 , pub g : f64 , pub a1 : f64 , pub a2 : f64 , pub b1 : f64 , pub b2 : f64 , pub k1 : f64 , pub k2 : f64 , }
}

pub mod m155 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (base) , link (upper , mass = 2.0 , com = [0.5 , 0.0 , 0.0]) , link (fore , mass = 1.0 , com = [0.35 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [1.0 , 0.0 , (0.0)]))] # [statics (frame (post , link = base , xyz = [0.0 , a , 0.0]) , frame (tip , link = fore , xyz = [0.7 , 0.0 , 0.0]))] # [statics (spring (elbow , joint = q2 , stiffness = k2 , rest = r2))] # [statics (spring (balancer , between = [post , fore] , stiffness = k1 , rest_length = 0.0))] # [statics (spring (coil , between = [post , tip] , stiffness = 50.0 , rest_length = l0))] # [statics (spring (gas , between = [post , tip] , force = f))] struct Mutant < T > { a : T , k1 : T , k2 : T , r2 : T , l0 : T , f : T , }
}

pub mod m156 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (l1_link , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (l2_link , mass = m2 , com = [0.0 / 2.0 , 0.0 , l2]) , link (l3_link , mass = m3 , com = [l3 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = l1_link , axis = z))] # [statics (joint (q2 , revolute , parent = l1_link , child = l2_link , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = l2_link , child = l3_link , axis = z , xyz = [l2 , 0.0 , 0.0]))] # [statics (frame (tip , link = l3_link , xyz = [l3 , 0.0 , 0.0]))] # [statics (contact (wrist_on_wall , frame = l3_link , plane = [- 1.0 , 0.0 , 0.0] , offset = - xw) , contact (tip_on_floor , frame = tip , plane = [0.0 , 1.0 , 0.0] , offset = yf))] pub struct Mutant { # [doc = " Link 1 length, m."] pub l1 : f64 , # [doc = " Link 2 length, m."] pub l2 : f64 , # [doc = " Link 3 length, m."] pub l3 : f64 , # [doc = " Link 1 mass, kg."] pub m1 : f64 , # [doc = " Link 2 mass, kg."] pub m2 : f64 , # [doc = " Link 3 mass, kg."] pub m3 : f64 , # [doc = " Gravitational acceleration, m/s²."] pub g : f64 , # [doc = " Wall position, m."] pub xw : f64 , # [doc = " Floor height, m."] pub yf : f64 , }
}

pub mod m157 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (bob , mass = m , com = [l , (0.0) , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (tip , link = bob , xyz = [l , 0.0 , 0.0]))] # [statics (constraint (rail = tip . x - x0))] pub struct Mutant { # [doc = " Rod length, m."] pub l : f64 , # [doc = " Bob mass, kg."] pub m : f64 , # [doc = " Gravitational acceleration, m/s²."] pub g : f64 , # [doc = " Rail position, m."] pub x0 : f64 , }
}

pub mod m158 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = (m_hand)))] # [statics (wrench (panda_hand_tcp))] struct Mutant { m_hand : f64 , }
}

pub mod m159 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (base = floating)] # [statics (link (torso , mass = 10.0 , com = [0.0 , 0.0 , 0.1]) , link (leg , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]))] # [statics (joint (hip , revolute , parent = torso , child = leg , axis = y))] # [statics (frame (foot , link = leg , xyz = [0.0 , 0.0 , - 0.4]) , wrench (foot))] # [statics ()] struct Mutant ;
}

pub mod m160 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (a , mass = 3.0 , com = [0.2 , 0.01 , 0.0]) , link (b , mass = 2.0 , com = [0.15 , 0.0 , - 0.02]))] # [statics [link (c , mass = m3 , com = [l3 / 2.0 , 0.0 , 0.0])]] # [statics (joint (j1 , revolute , parent = base , child = a , axis = y , xyz = [0.0 , 0.0 , 0.3]))] # [statics (joint (j2 , revolute , parent = a , child = b , axis = y , xyz = [0.4 , 0.0 , 0.0]))] # [statics (joint (j3 , revolute , parent = b , child = c , axis = - y , xyz = [0.3 , 0.0 , 0.0] , rpy = [0.0 , 0.3 , 0.0]))] # [statics (frame (tip , link = c , xyz = [l3 , 0.0 , 0.0]) , wrench (tip))] # [statics (constraint (height = tip . z - h , reach = powi (tip . x , 2) + tip . y * tip . y - r * r))] struct Mutant { l3 : f64 , m3 : f64 , h : f64 , r : f64 , }
}

pub mod m161 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 1_000.5]) , wrench (ee))] # [statics (constraint (wall = ee . x - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m162 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = m_hand))] struct Mutant { m_hand : f64 }
}

pub mod m163 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (tip , link = bob , xyz = [l , 0.0 , 0.0]))] # [statics (constraint (rail = tip . x - x0))] struct Mutant { # [doc = " Rod length, m."] pub l : f64 , # [doc = " Bob mass, kg."] pub m : f64 , # [doc = " Gravitational acceleration, m/s²."] pub g : f64 , # [doc = " Rail position, m."] pub x0 : f64 , }
}

pub mod m164 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass ())] # [statics (wrench (panda_hand_tcp) , constraint (flange_height = panda_link8 . z - 0.3))] struct Mutant { m_hand : f64 , }
}

pub mod m165 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/a1.urdf" , base = floating)] # [statics (frames = [FR_foot , FL_foot , RR_foot ,])] # [statics (wrench (FR_foot , FL_foot , RR_foot , RL_foot))] struct Mutant ;
}

pub mod m166 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (base) , link (upper , mass = 2.0 , com = [0.5 , 0.0 , 0.0]) , link (fore , mass = 1.0 , com = [0.35 , (0.0) , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [1.0 , 0.0 , 0.0]))] # [statics (frame (post , link = base , xyz = [0.0 , a , 0.0]) , frame (tip , link = fore , xyz = [0.7 , 0.0 , 0.0]))] # [statics (spring (elbow , joint = q2 , stiffness = k2 , rest = r2))] # [statics (spring (urdf , between = [post , fore] , stiffness = k1 , rest_length = 0.0))] # [statics (spring (coil , between = [post , tip] , stiffness = 50.0 , rest_length = l0))] # [statics (spring (gas , between = [post , tip] , force = f))] struct Mutant < T > { a : T , k1 : T , k2 : T , r2 : T , l0 : T , f : T , }
}

pub mod m167 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (thigh , mass = 2.0 , com = [0.0 , 0.0 , - (0.2)]) , link (shin , mass = 1.0) , joint (x , prismatic , parent = base , child = thigh , axis = x) , joint (knee , revolute , parent = thigh , child = shin , axis = y , xyz = [0.0 , 0.0 , - 0.4]) , frame (toe , link = shin , xyz = [0.1 , 0.0 , - 0.4]) , frame (heel , link = shin , xyz = [- 0.1 , 0.0 , - 0.4]) , contact (toe_floor , frame = toe , plane = [0.0 , 0.0 , 1.0] , offset = - 0.8 , friction = mu) , contact (heel_floor , frame = heel , plane = [0.0 , 0.0 , 1.0] , offset = - 0.8 , friction = 0.4) , contact (rail , frame = shin , plane = [0.0 , 1.0 , 0.0] , bilateral) ,)] struct Mutant { mu : f64 , }
}

pub mod m168 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , (0.0)])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]) , link (crank , mass = mc , com = [r / 2.0 , 0.0 , 0.0]) , link (coupler , mass = mp , com = [l1 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = base , child = crank , axis = z))] # [statics (joint (q4 , revolute , parent = crank , child = coupler , axis = z , xyz = [r , 0.0 , 0.0]))] # [statics (frame (coupler_end , link = coupler , xyz = [l1 , 0.0 , 0.0]) , frame (fore_pin , link = fore , xyz = [r , 0.0 , 0.0]) , frame (anchor1 , link = base , xyz = [0.0 , a1 , 0.0]) , frame (anchor2 , link = base , xyz = [0.0 , a2 , 0.0]) , frame (eye1 , link = upper , xyz = [b1 , 0.0 , 0.0]) , frame (eye2 , link = crank , xyz = [b2 , 0.0 , 0.0]))] # [statics (closure (parallelogram , frames = [coupler_end , fore_pin] , axes = [x , y]))] # [statics (spring (upper_spring , between = [anchor1 , eye1] , stiffness = k1 , rest_length = 0.0))] # [statics (spring (fore_spring , between = [anchor2 , eye2] , stiffness = k2 , rest_length = 0.0))] pub struct Mutant { pub l1 : f64 , pub l2 : f64 , pub r : f64 , pub m1 : f64 , pub m2 : f64 , pub mc : f64 , pub mp : f64 , pub g : f64 , pub a1 : f64 , pub a2 : f64 , pub b1 : f64 , pub b2 : f64 , pub k1 : f64 , pub k2 : f64 , }
}

pub mod m169 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - - g , 0.0])] # [statics (link (base) , link (slider) , link (bead , mass = m))] # [statics (joint (x , prismatic , parent = base , child = slider , axis = x))] # [statics (joint (y , prismatic , parent = slider , child = bead , axis = y))] # [statics (constraint (wire = x * x + y * y - r * r))] struct Mutant { m : f64 , g : f64 , r : f64 , }
}

pub mod m170 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 1_000.5])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0) , contact (floor , frame = ee , plane = [0.0 , 1.0 , 0.0] , offset = y0) , contact (ramp , frame = ee , plane = [- sin (alpha) , cos (alpha) , 0.0] , offset = d))] pub struct Mutant { # [doc = " Upper-arm length, m."] pub l1 : f64 , # [doc = " Forearm length, m."] pub l2 : f64 , # [doc = " Upper-arm mass, kg."] pub m1 : f64 , # [doc = " Forearm mass, kg."] pub m2 : f64 , # [doc = " Gravitational acceleration, m/s²."] pub g : f64 , # [doc = " Wall position, m."] pub x0 : f64 , # [doc = " Floor height, m."] pub y0 : f64 , # [doc = " Ramp inclination, rad."] pub alpha : f64 , # [doc = " Ramp offset `n\u{302}·p`, m."] pub d : f64 , }
}

pub mod m171 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/a1.urdf" ,)] struct Mutant ;
}

pub mod m172 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (ground) , link (crank , mass = 1.0 , com = [a / 2.0 , 0.0 , 0.0]) , link (coupler , mass = 2.0 , com = [b / 2.0 , 0.0 , 0.0]))] # [statics (link (rocker , mass = 1.5 , com = [c / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = ground , child = crank , axis = z))] # [statics (joint (q2 , revolute , parent = crank , child = coupler , axis = z , xyz = [a , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = ground , child = rocker , axis = z , xyz = [d , 0.0 , 0.0]))] # [statics (frame (coupler_end , link = coupler , xyz = [b , 0.0 , 0.0]) , frame (rocker_end , link = rocker , xyz = [c , 0.0 , 0.0]))] # [statics (closure (loop , frames = [coupler_end , rocker_end] , axes = [x , y]))] struct Mutant { a : f64 , b : f64 , c : f64 , d : f64 , }
}

pub mod m173 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (tip , link = bob , xyz = [l , 0.0 , 0.0]))] # [statics (constraint (rail = tip . x - x0))] struct Mutant { l : f64 , m : f64 , g : f64 , x0 : f64 }
}

pub mod m174 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (ground) , link (crank , mass = 1.0 , com = [a / 2.0 , 0.0 , 0.0]) , link (coupler , mass = 2.0 , com = [b / 2.0 , 0.0 , 0.0]))] # [statics (link (rocker , mass = 1.5 , com = [c / (2.0) , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = ground , child = crank , axis = z))] # [statics (joint (q2 , revolute , parent = crank , child = coupler , axis = z , xyz = [a , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = ground , child = rocker , axis = z , xyz = [d , 0.0 , 0.0]))] # [statics (frame (coupler_end , link = coupler , xyz = [b , 0.0 , 0.0]) , frame (rocker_end , link = rocker , xyz = [c , 0.0 , 0.0]))] # [statics (closure (loop , frames = [coupler_end , rocker_end] , axes = [x , y]))] struct Mutant { a : f64 , b : f64 , c : f64 , d : f64 , }
}

pub mod m175 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (ground) , link (l1 , mass = 1.0 , com = [0.2 , 0.0 , 0.0]) , link (l2 , mass = 1.0 , com = [0.25 , 0.0 , 0.0]))] # [statics (link (r1 , mass = 1.0 , com = [0.2 , 0.0 , 0.0]) , link (r2 , mass = 1.0 , com = [0.25 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = ground , child = l1 , axis = z))] # [statics (joint (q2 , revolute , parent = l1 , child = l2 , axis = z , xyz = [0.4 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = ground , child = r1 , axis = z , xyz = [d , 0.0 , 0.0]))] # [statics [joint (q4 , revolute , parent = r1 , child = r2 , axis = z , xyz = [0.4 , 0.0 , 0.0])]] # [statics (frame (left_end , link = l2 , xyz = [0.5 , 0.0 , 0.0]) , frame (right_end , link = r2 , xyz = [0.5 , 0.0 , 0.0]) , wrench (left_end))] # [statics (closure (tip , frames = [left_end , right_end] , axes = [x , y]))] struct Mutant { d : f64 , }
}

pub mod m176 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (base = floating , link (torso , mass = m_torso , com = [0.02 , - 0.01 , 0.15]) , link (thigh_l , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (shin_l , mass = 1.5 , com = [0.0 , 0.01 , - 0.2]) , link (thigh_r , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (arm , mass = 1.0 , com = [0.1 , 0.0 , 0.0]) , joint (hip_l , revolute , parent = torso , child = thigh_l , axis = y , xyz = [0.0 , 0.1 , 0.0]) , joint (knee_l , revolute , parent = thigh_l , child = shin_l , axis = [0.0 , 0.6 , 0.8] , xyz = [0.0 , 0.0 , - 0.4]) , joint (hip_r , revolute , parent = torso , child = thigh_r , axis = x , xyz = [0.0 , - 0.1 , 0.0] , rpy = [0.1 , 0.2 , 0.3]) , joint (shoulder , prismatic , parent = torso , child = arm , axis = z , xyz = [0.1 , 0.0 , 0.3]) , frame (foot_l , link = shin_l , xyz = [0.0 , 0.0 , - 0.4]) , frame (hand , link = arm , xyz = [0.25 , 0.0 , 0.0] , rpy = [0.0 , 0.5 , (0.0)]) , wrench (hand , foot_l) , contact (ground , frame = foot_l , plane = [0.0 , 0.0 , 1.0]) , spring (knee_spring , joint = knee_l , stiffness = 30.0 , rest = 0.2) ,)] struct Mutant { m_torso : f64 , }
}

pub mod m177 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (frame (probe , link = panda_hand_tcp , xyz = [0.0 , 0.0 , 0.1] , rpy = [0.0 , 0.0 , 0.5]))] # [statics (wrench () , constraint (flange_plane = panda_link8 . z - 0.3))] struct Mutant ;
}

pub mod m178 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , (0.0) , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0) , contact (wall_again , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m179 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/bolt.urdf" , base = floating)] struct Mutant ;
}

pub mod m180 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [- 0.0 , 0.0 , - 9.81])] # [statics (link (base) , link (rod , mass = 2.0 , com = [0.0 , 0.0 , 0.5]))] # [statics (joint (q , revolute , parent = base , child = rod , axis = y))] # [statics (frame (anchor , link = base , xyz = [0.0 , 0.0 , a]) , frame (eye , link = rod , xyz = [123456789012345678901234567890 , 0.0 , b]))] # [statics (spring (balancer , between = [anchor , eye] , stiffness = k , rest_length = l0))] struct Mutant < T > { a : T , b : T , k : T , l0 : T , }
}

pub mod m181 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , (0.0)]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (constraint (wall = ee . x - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 }
}

pub mod m182 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (tip , link = bob , xyz = [l , 0.0 , 0.0]))] # [statics (constraint (xyz = tip . x - x0))] struct Mutant { l : f64 , m : f64 , g : f64 , x0 : f64 , }
}

pub mod m183 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (base = floating , link (torso , mass = m_torso , com = [0.02 , - 0.01 , 0.15]) , link (thigh_l , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (shin_l , mass = 1.5 , com = [0.0 , 0.01 , - 0.2]) , link (thigh_r , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]) , link (arm , mass = 1.0 , com = [0.1 , 0.0 , 0.0]) , joint (hip_l , revolute , parent = torso , child = thigh_l , axis = y , xyz = [0.0 , 0.1 , 0.0]) , joint (knee_l , revolute , parent = thigh_l , child = shin_l , axis = [0.0 , 0.6 , 0.8] , xyz = [0.0 , 0.0 , - 0.4]) , joint (hip_r , revolute , parent = torso , child = thigh_r , axis = x , xyz = [0.0 , - 0.1 , 0.0] , rpy = [0.1 , 0.2 , 0.3]) , joint (shoulder , prismatic , parent = torso , child = arm , axis = z , xyz = [0.1 , 0.0 , 0.3]) , frame (foot_l , link = shin_l , xyz = [0.0 , 0.0 , - 0.4]) , frame (hand , link = arm , xyz = [0.25 , 0.0 , 0.0] , rpy = [0.0 , 0.5 , 0.0]) , wrench (hand , foot_l) , contact (ground , frame = foot_l , plane = [0.0 , 1e-12 , 1.0]) , spring (knee_spring , joint = knee_l , stiffness = 30.0 , rest = 0.2) ,)] struct Mutant { m_torso : f64 , }
}

pub mod m184 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = m_hand))] # [statics (wrench (panda_hand_tcp))] struct Mutant { m_hand : f64 }
}

pub mod m185 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.0 , - g])] # [statics (link (base) , link (rod , mass = m , com = [0.0 , 0.0 , l]))] # [statics (joint (q , revolute , parent = base , child = rod , axis = y))] # [statics (frame (anchor , link = base , xyz = [0.0 , 0.0 , a]) , frame (eye , link = rod , xyz = [0.0 , 0.0 , b]))] # [statics (spring (balancer , between = [anchor , eye] , stiffness = k , rest_length = 0.0))] struct Mutant { m : f64 , l : f64 , g : f64 , a : f64 , b : f64 , k : f64 }
}

pub mod m186 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (frame (post , link = panda_link0 , xyz = [0.0 , 0.0 , 0.6]) , frame (eye , link = panda_link2 , xyz = [0.0 , - 0.15 , 0.0]))] # [statics (spring (shoulder , between = [post , eye] , stiffness = k_shoulder , rest_length = 0.0))] # [statics (spring (elbow , joint = panda_joint4 , stiffness = k_elbow , rest = - 1.5))] # [statics (spring (finger , joint = panda_finger_joint2 , stiffness = 200.0 , rest = 0.01))] # [statics (spring (strut , between = [panda_link0 , panda_hand_tcp] , force = strut_force))] # [statics ()] struct Mutant { k_shoulder : f64 , k_elbow : f64 , strut_force : f64 , }
}

pub mod m187 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (tip , link = bob , xyz = [l , (0.0) , 0.0]))] # [statics (constraint (rail = tip . x - x0))] struct Mutant { l : f64 , m : f64 , g : f64 , x0 : f64 , }
}

pub mod m188 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (constraint (wall = ee . x))] struct Mutant < T > { l1 : T , l2 : T , m1 : T , m2 : T , g : T , x0 : T , }
}

pub mod m189 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (crate = "renamed_statics")] # [statics (link (base) , link (a , mass = num , com = [lambda , 0.0 , t0]) , link (b , mass = 1.0 , com = [s1 , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = a , axis = y))] # [statics (joint (wrenches , revolute , parent = a , child = b , axis = y , xyz = [c1 , 1e10f64 , 0.0]))] # [statics (frame (tip , link = b , xyz = [1.0 , 0.0 , 0.0]) , wrench (tip))] # [statics (constraint (lambda_c = tip . z - lambda))] struct Mutant { num : f64 , lambda : f64 , t0 : f64 , s1 : f64 , c1 : f64 , }
}

pub mod m190 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] struct Mutant { l : f64 , m : f64 , g : f64 , }
}

pub mod m191 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (body , mass = 3.0 , com = [0.0000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001 , 0.2 , 0.3]) , link (tail , mass = 0.5 , com = [0.3 , 0.0 , 0.0]) , joint (free , floating , child = body) , joint (wag , revolute , parent = body , child = tail , axis = z) ,)] struct Mutant ;
}

pub mod m192 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - (x0)) , contact (wall_again , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m193 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (crate = "renamed_statics")] # [statics (link (base) , link (a , mass = num , com = [lambda , 0.0 , t0]) , link (b , mass = 1.0 , com = [s1 , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = a , axis = y))] # [statics (joint (wrenches , revolute , parent = a , child = b , axis = y , xyz = [c1 , 0.0 , 0.0]))] # [statics (frame (tip , link = b , xyz = [1.0 , 0.0 , 0.0]) , wrench ())] # [statics (constraint (lambda_c = tip . z - lambda))] struct Mutant { num : f64 , lambda : f64 , t0 : f64 , s1 : f64 , c1 : f64 , }
}

pub mod m194 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 1e-200])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] struct Mutant { l : f64 , m : f64 , g : f64 , }
}

pub mod m195 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" ,)] struct Mutant ;
}

pub mod m196 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (turret , mass = 4.0 , com = [0.0 , 0.0 , 0.1]) , link (arm , mass = 2.5 , com = [0.2 , 0.0 , 0.0]))] # [statics (link (fore , mass = 1.5 , com = [0.15 , 0.0 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , 0.4]))] # [statics (joint (shoulder , revolute , parent = turret , child = arm , axis = y , xyz = [0.0 , 0.0 , 0.1]))] # [statics (joint (elbow , revolute , parent = arm , child = fore , axis = y , xyz = [0.4 , 0.0 , 0.0]))] # [statics (frame (tip , link = fore , xyz = [0.3 , 0.0 , 0.0]) , wrench (tip))] # [statics (contact (ball , frame = tip , sphere = [cx , 0.1 , 0.2] , radius = r))] # [statics (contact (bowl , frame = tip , sphere = [cx , 0.1 , 0.2] , radius = r , inside))] # [statics (contact (pipe , frame = tip , cylinder = [0.0 , 1.0 , 1.0] , through = [0.5 , 0.0 , 0.3] , radius = 0.1))] # [statics (contact (blob , frame = tip , surface = (x - cx) * (x - cx) + (y - 0.1) * (y - 0.1) + (z - 0.2) * (z - 0.2) - r * r , bilateral))] # [statics (closure (weld , frames = [tip , arm] , axes = [x , z] , align = [y , z]))] # [statics (distance (rod , frames = [tip , turret] , length = 0.5) , coupling (gear , joint = elbow , source = shoulder , ratio = - (2.0) , offset = 0.1))] struct Mutant { cx : f64 , r : f64 , }
}

pub mod m197 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (wrench () , constraint (flange_plane = panda_link8 . z - 0.3))] struct Mutant ;
}

pub mod m198 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = m_hand))] # [statics (wrench ())] struct Mutant { m_hand : f64 , }
}

pub mod m199 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass ())] struct Mutant { m7 : f64 , }
}

pub mod m200 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (base) , link (bob , mass = 1.0 , com = [0.0 , 0.0 , 0.5]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (post , link = base , xyz = [0.0 , 0.3 , 0.0]) , frame (tip , link = bob , xyz = [0.5 , 0.0 , 0.0]))] # [statics (spring (torsion , joint = q , stiffness = k , rest = 0.2))] # [statics (spring (balancer , between = [post , tip] , stiffness = 30.0 , rest_length = 0.0))] # [statics (spring (coil , between = [post , tip] , stiffness = 30.0 , rest_length = 0.1))] # [statics (spring (gas , between = [post , tip] , force = - 5.0))] struct Mutant { k : f64 , }
}

pub mod m201 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , (0.0)])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0) , contact (wall_again , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m202 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]) , link (crank , mass = mc , com = [r / 2.0 , 0.0 , 0.0]) , link (coupler , mass = mp , com = [l1 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = base , child = crank , axis = z))] # [statics (joint (q4 , revolute , parent = crank , child = coupler , axis = z , xyz = [r , 0.0 , 0.0]))] # [statics (frame (coupler_end , link = coupler , xyz = [l1 , 0.0 , (0.0)]) , frame (fore_pin , link = fore , xyz = [r , 0.0 , 0.0]) , frame (anchor1 , link = base , xyz = [0.0 , a1 , 0.0]) , frame (anchor2 , link = base , xyz = [0.0 , a2 , 0.0]) , frame (eye1 , link = upper , xyz = [b1 , 0.0 , 0.0]) , frame (eye2 , link = crank , xyz = [b2 , 0.0 , 0.0]))] # [statics (closure (parallelogram , frames = [coupler_end , fore_pin] , axes = [x , y]))] # [statics (spring (upper_spring , between = [anchor1 , eye1] , stiffness = k1 , rest_length = 0.0))] # [statics (spring (fore_spring , between = [anchor2 , eye2] , stiffness = k2 , rest_length = 0.0))] pub struct Mutant { pub l1 : f64 , pub l2 : f64 , pub r : f64 , pub m1 : f64 , pub m2 : f64 , pub mc : f64 , pub mp : f64 , pub g : f64 , pub a1 : f64 , pub a2 : f64 , pub b1 : f64 , pub b2 : f64 , pub k1 : f64 , pub k2 : f64 , }
}

pub mod m203 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics [link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0])]] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (constraint (wall = ee . x - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m204 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (ground) , link (crank , mass = 1.0 , com = [a / 2.0 , 0.0 , 0.0]) , link (coupler , mass = 2.0 , com = [b / 2.0 , 0.0 , 0.0]))] # [statics (link (rocker , mass = 1.5 , com = [c / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = ground , child = crank , axis = z))] # [statics (joint (q2 , revolute , parent = crank , child = coupler , axis = z , xyz = [a , 0.0 , 0.0]))] # [statics { joint (q3 , revolute , parent = ground , child = rocker , axis = z , xyz = [d , 0.0 , 0.0]) }] # [statics (frame (coupler_end , link = coupler , xyz = [b , 0.0 , 0.0]) , frame (rocker_end , link = rocker , xyz = [c , 0.0 , 0.0]))] # [statics (closure (loop , frames = [coupler_end , rocker_end] , axes = [x , y]))] struct Mutant { a : f64 , b : f64 , c : f64 , d : f64 , }
}

pub mod m205 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , - 1.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (constraint (wall = ee . x))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m206 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (turret , mass = 4.0 * m , com = [0.0 , 0.0 , 0.1 * s]) , link (arm , mass = 2.5 * m , com = [0.2 * s , 0.01 * s , 0.0]))] # [statics (link (fore , mass = 1.5 * m , com = [0.15 * s , 0.0 , 0.02 * s]) , link (slider , mass = 0.5 * m , com = [0.05 * s , 0.0 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , 0.4 * s]))] # [statics (joint (pitch , revolute , parent = turret , child = arm , axis = y , xyz = [0.05 * s , 0.0 , 0.1 * s] , rpy = [0.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000022250738585072014 , 0.0 , 0.0]))] # [statics (joint (elbow , revolute , parent = arm , child = fore , axis = [0.0 , 1.0 , 1.0] , xyz = [0.4 * s , 0.0 , 0.0]))] # [statics (joint (extend , prismatic , parent = fore , child = slider , axis = x , xyz = [0.3 * s , 0.0 , 0.0] , rpy = [0.0 , 0.2 , 0.1]))] # [statics (frame (tip , link = slider , xyz = [0.1 * s , 0.0 , 0.0]) , wrench (tip))] # [statics (constraint (table = tip . z - 0.1 * s))] struct Mutant { s : f64 , m : f64 , }
}

pub mod m207 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (frame (anchor , link = panda_link1 , xyz = [0.0 , 0.0 , a]) , frame (eye , link = panda_link2 , xyz = [ex , ey , 0.0]))] # [statics ()] struct Mutant < T > { # [doc = " Anchor height above the shoulder axis, m."] a : T , # [doc = " Eye on link 2 (`-y` runs along the upper arm), m."] ex : T , ey : T , # [doc = " Stiffness, N/m."] k : T , # [doc = " Free length, m."] l0 : T , }
}

pub mod m208 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (base = floating)] # [statics (link (torso , mass = 10.0 , com = [0.0 , 0.0 , 0.1]) , link (leg , mass = 2.0 , com = [0.0 , 0.0 , - 0.2]))] # [statics (joint (hip , revolute , parent = torso , child = leg , axis = y))] # [statics (frame (foot , link = leg , xyz = [0.0 , 0.0 , - 0.4]) , wrench ())] # [statics (contact (ground , frame = foot , plane = [0.0 , 0.0 , 1.0] , friction = 0.6))] struct Mutant ;
}

pub mod m209 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/torso_two_arms.urdf" , gravity = [0.0 , - 9.81 , (0.0)])] struct Mutant ;
}

pub mod m210 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (base) , link (bob , mass = 1.0 , com = [0.5 , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (post , link = base , xyz = [0.0 , 0.3 , 0.0]) , frame (tip , link = bob , xyz = [0.5 , 0.0 , 0.0]))] # [statics (spring (radius , joint = q , stiffness = k , rest = 0.2))] # [statics (spring (balancer , between = [post , tip] , stiffness = 30.0 , rest_length = 0.0))] # [statics (spring (coil , between = [post , tip] , stiffness = 30.0 , rest_length = 0.1))] # [statics (spring (gas , between = [post , tip] , force = - 5.0))] struct Mutant { k : f64 , }
}

pub mod m211 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics [gravity = [0.0 , - 9.81 , 0.0]]] # [statics (link (base) , link (upper , mass = 2.0 , com = [0.5 , 0.0 , 0.0]) , link (fore , mass = 1.0 , com = [0.35 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [1.0 , 0.0 , 0.0]))] # [statics (frame (post , link = base , xyz = [0.0 , a , 0.0]) , frame (tip , link = fore , xyz = [0.7 , 0.0 , 0.0]))] # [statics (spring (elbow , joint = q2 , stiffness = k2 , rest = r2))] # [statics (spring (balancer , between = [post , fore] , stiffness = k1 , rest_length = 0.0))] # [statics (spring (coil , between = [post , tip] , stiffness = 50.0 , rest_length = l0))] # [statics (spring (gas , between = [post , tip] , force = f))] struct Mutant < T > { a : T , k1 : T , k2 : T , r2 : T , l0 : T , f : T , }
}

pub mod m212 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (constraint (wall = ee . x - x0))] struct Mutant < T > { l1 : T , l2 : T , m1 : T , m2 : T , g : T , x0 : T , }
}

pub mod m213 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass (panda_hand = m_hand))] struct Mutant { m_hand : f64 , }
}

pub mod m214 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 5e-324 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m215 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (crate = "renamed_statics" , gravity = [0.0 , - 9.81 , (0.0)])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] struct Mutant { l : f64 , m : f64 , }
}

pub mod m216 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.0 , - g])] # [statics (link (base) , link (turret , mass = 4.0 , com = [0.0 , 0.0 , 0.1]) , link (arm , mass = 2.5 , com = [0.2 , 0.0 , 0.0]))] # [statics (link (slider , mass = ms , com = [0.05 , 0.02 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , (h)]))] # [statics (joint (pitch , revolute , parent = turret , child = arm , axis = y , xyz = [0.1 , 0.0 , 0.2] , rpy = [0.2 , 0.0 , 0.0]))] # [statics (joint (extend , prismatic , parent = arm , child = slider , axis = x , xyz = [0.3 , 0.0 , 0.0] , rpy = [0.0 , 0.0 , 0.4]))] # [statics (frame (tool , link = slider , xyz = [0.1 , 0.0 , 0.05] , rpy = [0.1 , 0.2 , 0.3]) , wrench (tool , arm))] # [statics (constraint (table = tool . z - 0.1 , coupling = pitch - 0.5 * yaw + extend * extend))] struct Mutant { h : f64 , ms : f64 , g : f64 , }
}

pub mod m217 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 3.141592653589793])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0) , contact (wall_again , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m218 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m219 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf" , urdf_mass ())] # [statics (wrench (panda_hand_tcp))] struct Mutant { m_hand : f64 , }
}

pub mod m220 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , - 100000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000.0]) , wrench (ee))] # [statics (constraint (wall = ee . x - x0))] struct Mutant < T > { l1 : T , l2 : T , m1 : T , m2 : T , g : T , x0 : T , }
}

pub mod m221 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001]))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0) , contact (floor , frame = ee , plane = [0.0 , 1.0 , 0.0] , offset = y0) , contact (ramp , frame = ee , plane = [- sin (alpha) , cos (alpha) , 0.0] , offset = d))] pub struct Mutant { # [doc = " Upper-arm length, m."] pub l1 : f64 , # [doc = " Forearm length, m."] pub l2 : f64 , # [doc = " Upper-arm mass, kg."] pub m1 : f64 , # [doc = " Forearm mass, kg."] pub m2 : f64 , # [doc = " Gravitational acceleration, m/s²."] pub g : f64 , # [doc = " Wall position, m."] pub x0 : f64 , # [doc = " Floor height, m."] pub y0 : f64 , # [doc = " Ramp inclination, rad."] pub alpha : f64 , # [doc = " Ramp offset `n\u{302}·p`, m."] pub d : f64 , }
}

pub mod m222 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (crate = "renamed_statics" , gravity = [0.0 , - 9.81 , 2147483647])] # [statics (link (base) , link (bob , mass = m , com = [l , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] struct Mutant { l : f64 , m : f64 , }
}

pub mod m223 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (frame (post , link = panda_link0 , xyz = [0.0 , 0.0 , 0.6]) , frame (eye , link = panda_link2 , xyz = [0.0 , - 0.15 , 0.0]))] # [statics (spring (shoulder , between = [eye , post] , stiffness = k_shoulder , rest_length = 0.0))] # [statics (spring (elbow , joint = panda_joint4 , stiffness = k_elbow , rest = - 1.5))] # [statics (spring (finger , joint = panda_finger_joint2 , stiffness = 200.0 , rest = 0.01))] # [statics (spring (strut , between = [panda_link0 , panda_hand_tcp] , force = strut_force))] # [statics (spring (coil , between = [panda_link1 , panda_link5] , stiffness = 150.0 , rest_length = 0.3))] struct Mutant { k_shoulder : f64 , k_elbow : f64 , strut_force : f64 , }
}

pub mod m224 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [(0.0) , - 9.81 , 0.0])] # [statics (link (base) , link (upper , mass = 1.0 , com = [0.5 , 0.0 , 0.0]) , link (fore , mass = 0.5 , com = [0.35 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [1.0 , 0.0 , 0.0]))] # [statics (frame (tip , link = fore , xyz = [0.7 , 0.0 , 0.0]) , frame (post , link = base , xyz = [0.2 , 1.1 , 0.0]))] # [statics (spring (gas , between = [tip , post] , force = f))] # [statics (spring (coil , between = [fore , post] , stiffness = k , rest_length = l0))] struct Mutant { f : f64 , k : f64 , l0 : f64 , }
}

pub mod m225 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.0 , - g])] # [statics (link (base) , link (rod , mass = m , com = [0.0 , 0.0 , l]))] # [statics (joint (coupling , revolute , parent = base , child = rod , axis = y))] # [statics (frame (anchor , link = base , xyz = [0.0 , 0.0 , a]) , frame (eye , link = rod , xyz = [0.0 , 0.0 , b]))] # [statics (spring (balancer , between = [anchor , eye] , stiffness = k , rest_length = 0.0))] struct Mutant { m : f64 , l : f64 , g : f64 , a : f64 , b : f64 , k : f64 , }
}

pub mod m226 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench ())] # [statics (constraint (wall = ee . x - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m227 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/torso_two_arms.urdf" , gravity = [0.0 , - (9.81) , 0.0])] struct Mutant ;
}

pub mod m228 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (turret , mass = 4.0 * m , com = [0.0 , 0.0 , 0.1 * s]) , link (arm , mass = 2.5 * m , com = [0.2 * s , 0.01 * s , 0.0]))] # [statics (link (fore , mass = 1.5 * m , com = [0.15 * s , 0.0 , 0.02 * s]) , link (slider , mass = 0.5 * m , com = [0.05 * s , 0.0 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , 0.4 * s]))] # [statics (joint (pitch , revolute , parent = turret , child = arm , axis = y , xyz = [0.05 * s , 0.0 , 0.1 * s] , rpy = [(0.3) , 0.0 , 0.0]))] # [statics (joint (elbow , revolute , parent = arm , child = fore , axis = [0.0 , 1.0 , 1.0] , xyz = [0.4 * s , 0.0 , 0.0]))] # [statics (joint (extend , prismatic , parent = fore , child = slider , axis = x , xyz = [0.3 * s , 0.0 , 0.0] , rpy = [0.0 , 0.2 , 0.1]))] # [statics (frame (tip , link = slider , xyz = [0.1 * s , 0.0 , 0.0]) , wrench (tip))] # [statics (constraint (table = tip . z - 0.1 * s))] struct Mutant { s : f64 , m : f64 , }
}

pub mod m229 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (form = recursive , gravity = [0.5 , - 1.0 , - 9.81] , link (base) , link (slider , mass = 1.5 , com = [0.1 , 0.0 , 0.05]) , link (arm , mass = 2.0 , com = [0.3 , 0.02 , - 0.01]) , link (bracket , mass = 0.4 , com = [0.0 , 0.05 , 0.0]) , link (forearm , mass = 0.8 , com = [0.2 , 0.0 , 0.0]) , joint (slide , prismatic , parent = base , child = slider , axis = [0.6 , 0.0 , 0.8] , xyz = [0.0 , 0.0 , 0.1]) , joint (shoulder , revolute , parent = slider , child = arm , axis = [0.48 , 0.6 , 0.64] , xyz = [0.1 , 0.0 , 0.2] , rpy = [0.1 , 0.2 , 0.3]) , joint (weld , fixed , parent = arm , child = bracket , xyz = [0.5 , 0.0 , 0.0] , rpy = [0.0 , 1.5707963267948966 , 0.0]) , joint (elbow , revolute , parent = bracket , child = forearm , axis = - y , xyz = [0.0 , 0.1 , 0.0]) , frame (tool , link = forearm , xyz = [0.4 , 0.0 , 0.05] , rpy = [0.3 , - 0 , 0.7]) ,)] struct Mutant ;
}

pub mod m230 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [179769313486231570000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000.0 , 0.0 , 0.0]))] # [statics (frame (ee , link = fore , xyz = [l2 , 0.0 , 0.0]) , wrench (ee))] # [statics (contact (wall , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0) , contact (wall_again , frame = ee , plane = [- 1.0 , 0.0 , 0.0] , offset = - x0))] struct Mutant { l1 : f64 , l2 : f64 , m1 : f64 , m2 : f64 , g : f64 , x0 : f64 , }
}

pub mod m231 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - g , 0.0])] # [statics (link (base) , link (upper , mass = m1 , com = [l1 / 2.0 , 0.0 , 0.0]) , link (fore , mass = m2 , com = [l2 / 2.0 , - 1.5 , 0.0]) , link (crank , mass = mc , com = [r / 2.0 , 0.0 , 0.0]) , link (coupler , mass = mp , com = [l1 / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = base , child = upper , axis = z))] # [statics (joint (q2 , revolute , parent = upper , child = fore , axis = z , xyz = [l1 , 0.0 , 0.0]))] # [statics (joint (q3 , revolute , parent = base , child = crank , axis = z))] # [statics (joint (q4 , revolute , parent = crank , child = coupler , axis = z , xyz = [r , 0.0 , 0.0]))] # [statics (frame (coupler_end , link = coupler , xyz = [l1 , 0.0 , 0.0]) , frame (fore_pin , link = fore , xyz = [r , 0.0 , 0.0]) , frame (anchor1 , link = base , xyz = [0.0 , a1 , 0.0]) , frame (anchor2 , link = base , xyz = [0.0 , a2 , 0.0]) , frame (eye1 , link = upper , xyz = [b1 , 0.0 , 0.0]) , frame (eye2 , link = crank , xyz = [b2 , 0.0 , 0.0]))] # [statics (closure (parallelogram , frames = [coupler_end , fore_pin] , axes = [x , y]))] # [statics (spring (upper_spring , between = [anchor1 , eye1] , stiffness = k1 , rest_length = 0.0))] # [statics (spring (fore_spring , between = [anchor2 , eye2] , stiffness = k2 , rest_length = 0.0))] pub struct Mutant { pub l1 : f64 , pub l2 : f64 , pub r : f64 , pub m1 : f64 , pub m2 : f64 , pub mc : f64 , pub mp : f64 , pub g : f64 , pub a1 : f64 , pub a2 : f64 , pub b1 : f64 , pub b2 : f64 , pub k1 : f64 , pub k2 : f64 , }
}

pub mod m232 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (link (base) , link (turret , mass = 4.0 , com = [0.0 , 0.0 , 0.1]) , link (upper , mass = 2.5 , com = [0.2 , 0.0 , 0.0]) , link (fore , mass = 1.5 , com = [0.15 , 0.0 , 0.0]))] # [statics (joint (yaw , revolute , parent = base , child = turret , axis = z , xyz = [0.0 , 0.0 , 0.4]))] # [statics (joint (shoulder , revolute , parent = turret , child = upper , axis = y , xyz = [0.0 , 0.0 , 0.1]))] # [statics (joint (elbow , revolute , parent = upper , child = fore , axis = y , xyz = [0.4 , 0.0 , 0.0]))] # [statics (frame (tip , link = fore , xyz = [0.3 , 0.0 , 0.0]))] # [statics (contact (ball , frame = tip , sphere = [cx , cy , cz] , radius = r))] pub struct Mutant { # [doc = " Sphere centre x, m."] pub cx : f64 , # [doc = " Sphere centre y, m."] pub cy : f64 , # [doc = " Sphere centre z, m."] pub cz : f64 , # [doc = " Sphere radius, m."] pub r : f64 , }
}

pub mod m233 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 0.0 , - 9.81])] # [statics (link (base) , link (rod , mass = 2.0 , com = [0.0 , (0.0) , 0.5]))] # [statics (joint (q , revolute , parent = base , child = rod , axis = y))] # [statics (frame (anchor , link = base , xyz = [0.0 , 0.0 , a]) , frame (eye , link = rod , xyz = [0.0 , 0.0 , b]))] # [statics (spring (balancer , between = [anchor , eye] , stiffness = k , rest_length = l0))] struct Mutant < T > { a : T , b : T , k : T , l0 : T , }
}

pub mod m234 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (wrench (panda_hand_tcp) , constraint (flange_plane = panda_link8 . z - - 0.3))] struct Mutant ;
}

pub mod m235 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [(0.0) , 0.0 , - g])] # [statics (link (base) , link (rod , mass = m , com = [0.0 , 0.0 , l]))] # [statics (joint (q , revolute , parent = base , child = rod , axis = y))] # [statics (spring (torsion , joint = q , stiffness = k , rest = q0))] struct Mutant { m : f64 , l : f64 , g : f64 , k : f64 , q0 : f64 , }
}

pub mod m236 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/corpus/bolt.urdf" ,)] struct Mutant ;
}

pub mod m237 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , - 9.81 , 0.0])] # [statics (link (ground) , link (crank , mass = m1 , com = [a / 2.0 , 0.0 , 0.0]) , link (coupler , mass = m2 , com = [b / 2.0 , 0.0 , 0.0]) , link (rocker , mass = m3 , com = [c / 2.0 , 0.0 , 0.0]))] # [statics (joint (q1 , revolute , parent = ground , child = crank , axis = z))] # [statics (joint (q2 , revolute , parent = crank , child = coupler , axis = z , xyz = [a , 0.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000022250738585072014 , 0.0]))] # [statics (joint (q3 , revolute , parent = ground , child = rocker , axis = z , xyz = [d , 0.0 , 0.0]))] # [statics (frame (coupler_end , link = coupler , xyz = [b , 0.0 , 0.0]) , frame (rocker_end , link = rocker , xyz = [c , 0.0 , 0.0]) , frame (load , link = coupler , xyz = [u , v , 0.0]) , wrench (load))] # [statics (closure (loop , frames = [coupler_end , rocker_end] , axes = [x , y]))] pub struct Mutant { # [doc = " Crank length, m."] pub a : f64 , # [doc = " Coupler length, m."] pub b : f64 , # [doc = " Rocker length, m."] pub c : f64 , # [doc = " Ground length (distance between the fixed pivots), m."] pub d : f64 , # [doc = " Crank mass, kg."] pub m1 : f64 , # [doc = " Coupler mass, kg."] pub m2 : f64 , # [doc = " Rocker mass, kg."] pub m3 : f64 , # [doc = " Payload point along the coupler, m."] pub u : f64 , # [doc = " Payload point across the coupler, m."] pub v : f64 , }
}

pub mod m238 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (gravity = [0.0 , 9.81 , 0.0])] # [statics (link (base) , link (bob , mass = 1.0 , com = [0.5 , 0.0 , 0.0]))] # [statics (joint (q , revolute , parent = base , child = bob , axis = z))] # [statics (frame (post , link = base , xyz = [0.0 , 0.3 , 0.0]) , frame (tip , link = bob , xyz = [0.5 , 0.0 , 0.0]))] # [statics (spring (torsion , joint = q , stiffness = k , rest = 0.2))] # [statics (spring (balancer , between = [post , tip] , stiffness = 30.0 , rest_length = 0.0))] # [statics (spring (coil , between = [post , tip] , stiffness = 30.0 , rest_length = 0.1))] # [statics (spring (gas , between = [post , tip] , force = - 5.0))] struct Mutant { k : f64 , }
}

pub mod m239 {
    #[allow(unused_imports)]
    use super::*;
    #[derive(ConstrainedStatics)]
    # [statics (urdf = "tests/robots/panda.urdf")] # [statics (frame (probe , link = panda_hand_tcp))] # [statics (wrench (panda_hand_tcp) , constraint (flange_plane = panda_link8 . z - 0.3))] struct Mutant ;
}

/// Mutants in this file.
pub const MUTANTS: usize = 240;
