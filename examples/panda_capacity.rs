//! The payload the Franka Panda can hold at its tool centre point across its workspace, from
//! the effort limits of its published URDF: a map over 20,000 configurations (`map::evaluate`,
//! in parallel on rayon's pool: the workspace's examples build the runtime with its `rayon`
//! feature), written as CSV and drawn as an SVG heat map of the tool positions.
//!
//! Joint 1 is vertical, so the capacity does not depend on it: the map samples joints 2–7
//! within their limits (joint 1 at 0, fingers closed) and draws the side view, the tool's
//! distance from the base axis against its height. Each cell shows the largest payload over
//! the configurations that put the tool there (the best the arm can do at that point).
//!
//! ```sh
//! cargo run --release --example panda_capacity        # target/panda_capacity.{csv,svg}
//! cargo run --example panda_capacity -- /tmp/panda      # /tmp/panda.{csv,svg}
//! ```

use constrained_statics::capacity::{payload_capacity, CapacityOptions};
use constrained_statics::map;
use constrained_statics::nalgebra::{SVector, Vector3};
use constrained_statics::ConstrainedStatics;
use plotters::prelude::*;
use std::io::Write;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf")]
struct Panda;

type Q = SVector<f64, 8>;

/// What the map keeps of one configuration.
#[derive(Clone, Copy, Default)]
struct Point {
    /// Tool position, m.
    tool: Vector3<f64>,
    /// The largest payload, kg (0 when the arm cannot hold even itself there; infinite never
    /// happens for the Panda, whose tool always loads some joint).
    payload: f64,
    /// The joint whose limit sets it (1-based), 0 when none.
    limiting: usize,
}

/// A fixed, portable sequence (SplitMix64).
struct Seq(u64);

impl Seq {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

const CONFIGURATIONS: usize = 20_000;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let stem = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/panda_capacity".to_string());
    if let Some(dir) = std::path::Path::new(&stem).parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir)?;
        }
    }
    let limits = Panda::JOINT_LIMITS;
    let mut seq = Seq(2026);
    let configurations: Vec<Q> = (0..CONFIGURATIONS)
        .map(|_| {
            Q::from_fn(|i, _| match i {
                0 | 7 => 0.0,
                _ => limits[i].lower + (limits[i].upper - limits[i].lower) * seq.unit(),
            })
        })
        .collect();
    let tcp = Panda::frame("panda_hand_tcp").expect("the URDF has a TCP frame");
    let gravity = Vector3::new(0.0, 0.0, -9.81);
    let options = CapacityOptions::default();
    let mut points = vec![Point::default(); configurations.len()];
    let start = std::time::Instant::now();
    map::evaluate(&configurations, &mut points, |q| {
        let tool = Panda.frame_position(tcp, q);
        match payload_capacity(&Panda, tcp, q, &gravity, &Vector3::zeros(), &options) {
            Ok(c) if c.holds_unloaded() => Point {
                tool,
                payload: c.max,
                limiting: c.max_limit.map_or(0, |l| l.joint + 1),
            },
            _ => Point {
                tool,
                payload: 0.0,
                limiting: 0,
            },
        }
    })?;
    let elapsed = start.elapsed();

    let csv = format!("{stem}.csv");
    let mut out = std::io::BufWriter::new(std::fs::File::create(&csv)?);
    writeln!(out, "x_m,y_m,z_m,payload_kg,limiting_joint")?;
    for p in &points {
        writeln!(
            out,
            "{:.6},{:.6},{:.6},{:.6},{}",
            p.tool.x, p.tool.y, p.tool.z, p.payload, p.limiting
        )?;
    }
    out.flush()?;

    let mut payloads: Vec<f64> = points.iter().map(|p| p.payload).collect();
    payloads.sort_by(f64::total_cmp);
    let mut by_joint = [0usize; 9];
    for p in &points {
        by_joint[p.limiting] += 1;
    }
    println!(
        "Franka Panda, payload at panda_hand_tcp over {} configurations (joint 1 at 0, fingers closed)",
        points.len()
    );
    println!(
        "  payload: min {:.2} kg, median {:.2} kg, 90th percentile {:.2} kg, max {:.2} kg",
        payloads[0],
        payloads[payloads.len() / 2],
        payloads[payloads.len() * 9 / 10],
        payloads[payloads.len() - 1]
    );
    let limiting: Vec<String> = (1..9)
        .filter(|&j| by_joint[j] > 0)
        .map(|j| format!("joint {j}: {}", by_joint[j]))
        .collect();
    println!("  limiting joint: {}", limiting.join(", "));
    println!(
        "  map: {:.1} ms ({:.0} configurations/s; see docs/performance.md for measured throughput)",
        elapsed.as_secs_f64() * 1e3,
        points.len() as f64 / elapsed.as_secs_f64(),
    );
    let svg = format!("{stem}.svg");
    draw(&svg, &points)?;
    println!("  written: {csv}, {svg}");
    Ok(())
}

/// Blue (light) to red (heavy).
fn colour(t: f64) -> RGBColor {
    let t = t.clamp(0.0, 1.0);
    let stops = [
        (49.0, 54.0, 149.0),
        (116.0, 173.0, 209.0),
        (254.0, 224.0, 144.0),
        (215.0, 48.0, 39.0),
    ];
    let x = t * (stops.len() - 1) as f64;
    let i = (x.floor() as usize).min(stops.len() - 2);
    let f = x - i as f64;
    let mix = |a: f64, b: f64| (a + (b - a) * f).round() as u8;
    let (a, b) = (stops[i], stops[i + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The heat map: cells of 2 cm in (distance from the base axis, height), each coloured by the
/// largest payload of the configurations in it.
fn draw(path: &str, points: &[Point]) -> Result<(), Box<dyn std::error::Error>> {
    let (cell, r_max, z_min, z_max) = (0.02, 1.0, -0.4, 1.4);
    let (cols, rows) = ((r_max / cell) as usize, ((z_max - z_min) / cell) as usize);
    let mut best = vec![f64::NAN; cols * rows];
    for p in points {
        let r = p.tool.x.hypot(p.tool.y);
        let (c, k) = ((r / cell) as isize, ((p.tool.z - z_min) / cell) as isize);
        if (0..cols as isize).contains(&c) && (0..rows as isize).contains(&k) {
            let b = &mut best[k as usize * cols + c as usize];
            if b.is_nan() || p.payload > *b {
                *b = p.payload;
            }
        }
    }
    // The scale ends at the 95th percentile of the cells: a few poses with the wrist above the
    // shoulder hold far more, and would wash the rest out.
    let mut cells: Vec<f64> = best.iter().copied().filter(|x| x.is_finite()).collect();
    cells.sort_by(f64::total_cmp);
    let top = cells[cells.len() * 95 / 100].ceil();
    let root = SVGBackend::new(path, (760, 900)).into_drawing_area();
    root.fill(&WHITE)?;
    let (plot, legend) = root.split_horizontally(640);
    let mut chart = ChartBuilder::on(&plot)
        .caption(
            format!("Franka Panda: payload at the TCP (kg, scale capped at {top} kg)"),
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..r_max, z_min..z_max)?;
    chart
        .configure_mesh()
        .x_desc("distance from the base axis (m)")
        .y_desc("height (m)")
        .draw()?;
    chart.draw_series(
        best.iter()
            .enumerate()
            .filter(|(_, v)| !v.is_nan())
            .map(|(i, &v)| {
                let (c, k) = ((i % cols) as f64, (i / cols) as f64);
                let (x, z) = (c * cell, z_min + k * cell);
                Rectangle::new([(x, z), (x + cell, z + cell)], colour(v / top).filled())
            }),
    )?;
    // The colour scale.
    let mut scale = ChartBuilder::on(&legend)
        .margin_top(50)
        .margin_bottom(52)
        .margin_right(50)
        .y_label_area_size(40)
        .build_cartesian_2d(0.0..1.0, 0.0..top)?;
    scale
        .configure_mesh()
        .disable_x_mesh()
        .disable_x_axis()
        .y_label_style(("sans-serif", 14))
        .draw()?;
    let steps = 100;
    scale.draw_series((0..steps).map(|i| {
        let (a, b) = (
            top * i as f64 / steps as f64,
            top * (i + 1) as f64 / steps as f64,
        );
        Rectangle::new(
            [(0.0, a), (1.0, b)],
            colour(i as f64 / steps as f64).filled(),
        )
    }))?;
    root.present()?;
    Ok(())
}
