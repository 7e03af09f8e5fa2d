//! Documentation generated from the variable table and the model: the FMU's
//! `documentation/index.html` (a standalone page with an SVG figure of the default
//! experiment, computed by the model when the FMU is built) and `docs/variables.md`
//! (every variable, the enumerations and the refused parameter values). `cargo xtask
//! bless` writes `docs/variables.md`; a test fails when the committed file differs.

use crate::model_description::{model_description, start_text};
use quadblast::model::params::HOVER_THRUST;
use quadblast::model::{Outputs, Parameters};
use quadblast::variables::{
    enum_types, Causality, Kind, Var, CITATION, DEFAULT_START_TIME, DEFAULT_STEP_SIZE, DEFAULT_STOP_TIME,
    LOG_CATEGORIES, VARIABLES,
};

/// Where the generated variable reference lives, relative to the workspace root.
pub const VARIABLES_MD_PATH: &str = "docs/variables.md";

/// HTML text and attributes take the same escapes as XML attributes.
fn html_escape(text: &str) -> String {
    fmu_build::escape_attr(text)
}

fn unit_text(v: &Var) -> String {
    match (v.unit, v.display_unit) {
        (Some(u), Some(d)) => format!("{u} (display {d})"),
        (Some(u), None) => u.to_string(),
        _ => String::new(),
    }
}

fn of_causality(c: Causality) -> impl Iterator<Item = &'static Var> {
    VARIABLES.iter().filter(move |v| v.causality == c)
}

fn html_table(out: &mut String, header: &[&str], rows: Vec<Vec<String>>) {
    out.push_str("<table>\n<thead><tr>");
    for h in header {
        out.push_str(&format!("<th>{}</th>", html_escape(h)));
    }
    out.push_str("</tr></thead>\n<tbody>\n");
    for row in rows {
        out.push_str("<tr>");
        for (i, cell) in row.iter().enumerate() {
            if i == 0 {
                out.push_str(&format!("<td><code>{}</code></td>", html_escape(cell)));
            } else {
                out.push_str(&format!("<td>{}</td>", html_escape(cell)));
            }
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</tbody>\n</table>\n");
}

fn variable_rows(c: Causality, with_start: bool, with_range: bool) -> Vec<Vec<String>> {
    of_causality(c)
        .map(|v| {
            let mut row = vec![v.name.to_string(), v.vr.to_string(), v.type_text().to_string(), unit_text(v)];
            if with_start {
                row.push(start_text(v));
            }
            if with_range {
                row.push(v.range_text());
            }
            row.push(v.description.to_string());
            row
        })
        .collect()
}

/// The real parameters the model checks that are variables of this FMU.
fn checked_names() -> Vec<&'static str> {
    Parameters::checked_names().into_iter().filter(|n| VARIABLES.iter().any(|v| v.name == *n)).collect()
}

/// The rows of the invalid-parameter table: (parameter, refused values).
pub fn refused_parameter_rows() -> Vec<(String, String)> {
    let mut rows: Vec<(String, String)> = checked_names()
        .into_iter()
        .map(|name| {
            let allowed = Parameters::range_text(name).unwrap_or("");
            (name.to_string(), format!("anything outside {allowed}, NaN, +-Inf"))
        })
        .collect();
    for v in VARIABLES.iter().filter(|v| v.kind() == Kind::Enumeration) {
        if let Some(ty) = v.enum_type() {
            rows.push((
                v.name.to_string(),
                format!("any integer other than {} (refused already by fmi2SetInteger)", ty.items_text()),
            ));
        }
    }
    rows.push((
        "initial position, blast position, radii".to_string(),
        "any sphere whose surface reaches the charge (centre distance d <= R): the charge is a point outside the vehicle".to_string(),
    ));
    rows
}

/// The FMU's `documentation/index.html`: a complete standalone page.
pub fn documentation_html() -> String {
    let md = model_description();
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    h.push_str("<title>QuadBlast FMU</title>\n<style>\n");
    h.push_str("body{font-family:system-ui,sans-serif;max-width:70em;margin:2em auto;padding:0 1em;line-height:1.45;color:#222}\n");
    h.push_str("table{border-collapse:collapse;margin:1em 0;font-size:0.92em}\n");
    h.push_str("th,td{border:1px solid #bbb;padding:0.25em 0.5em;vertical-align:top;text-align:left}\n");
    h.push_str("th{background:#eee}\ncode{font-family:ui-monospace,monospace}\n");
    h.push_str("</style>\n</head>\n<body>\n");
    h.push_str("<h1>QuadBlast</h1>\n");
    h.push_str(&format!(
        "<p>FMI 2.0 Co-Simulation FMU, version {}, GUID <code>{}</code>.</p>\n",
        html_escape(&md.version),
        html_escape(&md.guid)
    ));

    h.push_str("<h2>What the model is</h2>\n");
    h.push_str(&format!(
        "<p>A quadrotor UAV hit by the blast wave of an explosive charge, after {}. \
The vehicle is five spheres: a body sphere at the centre of mass G and four motor spheres at the ends of the arms (rotor 1 front-right, 2 rear-left, 3 front-left, 4 rear-right); the arms carry mass but no load. \
The blast is a point charge of W kg TNT: its peak overpressure and positive-phase duration follow Sadovskiy's law (or are given directly), the pressure history is the Friedlander waveform, \
the front travels at the distance-dependent speed c(x) = a_c x^b_c + c_inf, and the blast wind behind the front follows Dewey's fits. \
On each sphere the FMU integrates the diffractive pressure load of the convected wave in closed form (planar front) or by quadrature (spherical front), adds the drag of the air flow relative to the sphere, \
and integrates the six-degree-of-freedom rigid-body motion with its own error-controlled integrator, independent of the host's communication step. \
Every sphere's loads are evaluated at its current position, so the arrival order across the vehicle follows from the geometry while it moves and rotates.</p>\n",
        html_escape(CITATION)
    ));
    h.push_str("<p>Frames: inertial North-East-Down (gravity along +z), body x forward, y right, z down. Attitude: the unit quaternion of the body-to-inertial rotation (Hamilton convention) and its 3-2-1 Euler angles. SI units throughout (display units: kPa, deg, deg/s, ms).</p>\n");
    h.push_str(&format!(
        "<p>Default experiment: start {} s, stop {} s, communication step {} s (the internal integrator is independent of the step). The default scenario is the paper's sensitivity case: W = 10 kg at the origin, the vehicle hovering 5 m away, above and to the side of the charge.</p>\n",
        DEFAULT_START_TIME, DEFAULT_STOP_TIME, DEFAULT_STEP_SIZE
    ));

    h.push_str("<h2>The default scenario</h2>\n");
    h.push_str(&default_scenario_figure());
    let header_io = ["name", "value reference", "type", "unit", "start", "description"];
    h.push_str("<h2>Inputs</h2>\n");
    h.push_str("<p>Thrust commands, continuous, clamped to [0, max_thrust] inside the FMU. The start value is hover thrust for the default vehicle (m g / 4); a host that changes masses or g sets its own thrusts.</p>\n");
    html_table(&mut h, &header_io, variable_rows(Causality::Input, true, false));

    h.push_str("<h2>Outputs</h2>\n");
    h.push_str("<p>All outputs are continuous, have no direct feedthrough from the inputs (dependencies=\"\") and can be read from initialization mode on.</p>\n");
    html_table(
        &mut h,
        &["name", "value reference", "type", "unit", "description"],
        variable_rows(Causality::Output, false, false),
    );

    h.push_str("<h2>Parameters</h2>\n");
    h.push_str("<p>All parameters have variability fixed: set them after fmi2Instantiate and before fmi2ExitInitializationMode. Ranges are checked at fmi2ExitInitializationMode.</p>\n");
    html_table(
        &mut h,
        &["name", "value reference", "type", "unit", "start", "allowed", "description"],
        variable_rows(Causality::Parameter, true, true),
    );

    h.push_str("<h2>Calculated parameters</h2>\n");
    html_table(
        &mut h,
        &["name", "value reference", "type", "unit", "description"],
        variable_rows(Causality::CalculatedParameter, false, false),
    );

    h.push_str("<h2>Enumerations</h2>\n");
    let mut rows = Vec::new();
    for t in enum_types() {
        for (i, (name, description)) in t.items.iter().enumerate() {
            rows.push(vec![t.name.to_string(), (i + 1).to_string(), name.to_string(), description.to_string()]);
        }
    }
    html_table(&mut h, &["type", "value", "item", "description"], rows);

    h.push_str("<h2>Validity ranges</h2>\n");
    h.push_str("<p>Outside these ranges the model still runs (by extrapolation) and says so once per instance through the FMI logger (category logStatusWarning), naming the quantity, its value and the range:</p>\n<ul>\n");
    h.push_str("<li>Sadovskiy's overpressure and duration law: scaled distance S = d / W^(1/3) in [1, 15] m/kg^(1/3);</li>\n");
    h.push_str("<li>Dewey's blast-wind fits: S in [3.37, 8.76] m/kg^(1/3) (below S0 = 1.983489191 each fit parameter follows its tangent line);</li>\n");
    h.push_str("<li>a constant drag coefficient: wind below Mach 1.</li>\n</ul>\n");
    h.push_str("<p>The default scenario (S = 2.32) lies outside the Dewey range with wind above Mach 1 and logs its warning.</p>\n");

    h.push_str("<h2>Refused parameter values</h2>\n");
    h.push_str("<p>fmi2ExitInitializationMode answers fmi2Error, with a message naming the variable, its value and the allowed range, for:</p>\n");
    html_table(
        &mut h,
        &["parameter", "refused"],
        refused_parameter_rows().into_iter().map(|(a, b)| vec![a, b]).collect(),
    );
    h.push_str("<p>If a sphere reaches the charge during the run, or the state stops being finite, fmi2DoStep answers fmi2Error with a message, and fmi2GetRealStatus(fmi2LastSuccessfulTime) gives the last good time.</p>\n");

    h.push_str("<h2>FMI capabilities and behaviour</h2>\n<ul>\n");
    h.push_str("<li>FMI 2.0 Co-Simulation; any number of instances, in any threads; no global mutable state.</li>\n");
    h.push_str("<li>canHandleVariableCommunicationStepSize: any step 0 &lt; h &lt;= 1000 s (1e-13 included) ends exactly at t + h (longer intervals are split by the host); the communication point is accepted within 1e-9 max(1, |t|) of the FMU's time; a step may overshoot a defined stop time by the same tolerance and then ends at the stop time.</li>\n");
    h.push_str("<li>canGetAndSetFMUstate, canSerializeFMUstate: restoring a state continues bit for bit like the uninterrupted run; serialized states are little-endian, carry a magic, a format version and the GUID, and are validated on load. A state may be restored into another instance of the same FMU.</li>\n");
    h.push_str("<li>canNotUseMemoryManagementFunctions: the host's allocateMemory/freeMemory callbacks are not used (they may be NULL).</li>\n");
    h.push_str("<li>canInterpolateInputs false, maxOutputDerivativeOrder 0, providesDirectionalDerivative false: fmi2SetRealInputDerivatives, fmi2GetRealOutputDerivatives, fmi2GetDirectionalDerivative and fmi2CancelStep answer fmi2Error.</li>\n");
    h.push_str("<li>fmi2GetRealStatus(fmi2LastSuccessfulTime) and fmi2GetBooleanStatus(fmi2Terminated) (always false: the model never asks to stop) are provided; other status queries answer fmi2Discard.</li>\n");
    h.push_str("<li>A call in the wrong state logs \"Illegal call sequence\" and answers fmi2Error without changing anything; so do invalid arguments (NULL pointers, unknown or wrong-type value references, setting an output or a fixed parameter after initialization). Refused parameters and failed steps put the instance in state error, from which fmi2Reset or fmi2SetFMUstate recover.</li>\n");
    h.push_str("<li>Messages are formatted by the FMU; '%' and '#' are escaped as '%%' and '##' for the host's printf-like logger. Errors are always logged, other messages per fmi2SetDebugLogging.</li>\n</ul>\n");
    h.push_str("<h3>Log categories</h3>\n");
    html_table(
        &mut h,
        &["category", "description"],
        LOG_CATEGORIES.iter().map(|(n, d)| vec![n.to_string(), d.to_string()]).collect(),
    );
    h.push_str("<h3>Value references</h3>\n");
    h.push_str("<p>Unique across all types and never reused once released: 1-4 Real inputs, 100-136 Real outputs, 1000-1039 Real parameters, 2000-2010 calculated parameters, 3000 Boolean parameter, 4000-4004 enumeration parameters (fmi2GetInteger / fmi2SetInteger).</p>\n");
    h.push_str("</body>\n</html>\n");
    h
}

// ---------------------------------------------------------------------------
// The documentation's figure: the default experiment, run by the model crate
// ---------------------------------------------------------------------------

/// One panel of the documentation figure: title, y-axis label, series (label, colour, values).
struct Panel {
    title: &'static str,
    ylabel: &'static str,
    series: Vec<(&'static str, &'static str, Vec<f64>)>,
}

/// "Nice" tick values covering [lo, hi] (about five).
fn nice_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = (hi - lo).max(1e-300);
    let raw = span / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0].iter().map(|m| m * mag).find(|&s| s >= raw).unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

fn tick_text(v: f64) -> String {
    let t = format!("{:.6}", v);
    let t = t.trim_end_matches('0').trim_end_matches('.').to_string();
    if t == "-0" { "0".into() } else { t }
}

/// An SVG of `panels` (2 columns) over the shared time axis `t_ms`.
fn svg_panels(t_ms: &[f64], panels: &[Panel], caption: &str) -> String {
    let (pw, ph) = (430.0, 210.0); // panel size incl. margins
    let (ml, mr, mt, mb) = (62.0, 12.0, 26.0, 40.0);
    let cols = 2;
    let rows = panels.len().div_ceil(cols);
    let (w, hgt) = (pw * cols as f64, ph * rows as f64 + 24.0);
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{hgt}\" viewBox=\"0 0 {w} {hgt}\" \
font-family=\"sans-serif\" font-size=\"11\" role=\"img\" aria-label=\"{}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
        html_escape(caption)
    );
    let (t0, t1) = (t_ms[0], t_ms[t_ms.len() - 1]);
    for (i, panel) in panels.iter().enumerate() {
        let (ox, oy) = ((i % cols) as f64 * pw, (i / cols) as f64 * ph);
        let (x0, x1, y0, y1) = (ox + ml, ox + pw - mr, oy + mt, oy + ph - mb);
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for (_, _, v) in &panel.series {
            for &y in v {
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
        if hi - lo < 1e-12 * hi.abs().max(1.0) {
            lo -= 1.0;
            hi += 1.0;
        }
        let pad = 0.05 * (hi - lo);
        let (lo, hi) = (lo - pad, hi + pad);
        let sx = |t: f64| x0 + (t - t0) / (t1 - t0) * (x1 - x0);
        let sy = |y: f64| y1 - (y - lo) / (hi - lo) * (y1 - y0);
        out.push_str(&format!(
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"12\" font-weight=\"bold\">{}</text>\n",
            x0, oy + 16.0, html_escape(panel.title)
        ));
        for tv in nice_ticks(lo, hi) {
            let y = sy(tv);
            out.push_str(&format!(
                "<line x1=\"{x0:.1}\" y1=\"{y:.1}\" x2=\"{x1:.1}\" y2=\"{y:.1}\" stroke=\"#e4e4e4\"/>\
<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>\n",
                x0 - 4.0, y + 4.0, tick_text(tv)
            ));
        }
        for tv in nice_ticks(t0, t1) {
            let x = sx(tv);
            out.push_str(&format!(
                "<line x1=\"{x:.1}\" y1=\"{y0:.1}\" x2=\"{x:.1}\" y2=\"{y1:.1}\" stroke=\"#e4e4e4\"/>\
<text x=\"{x:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>\n",
                y1 + 14.0, tick_text(tv)
            ));
        }
        out.push_str(&format!(
            "<rect x=\"{x0:.1}\" y=\"{y0:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"none\" stroke=\"#444\"/>\n",
            x1 - x0, y1 - y0
        ));
        out.push_str(&format!(
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">time t [ms]</text>\n",
            (x0 + x1) / 2.0, y1 + 30.0
        ));
        out.push_str(&format!(
            "<text transform=\"translate({:.1},{:.1}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
            ox + 14.0, (y0 + y1) / 2.0, html_escape(panel.ylabel)
        ));
        for (k, (label, colour, v)) in panel.series.iter().enumerate() {
            let pts: Vec<String> = t_ms.iter().zip(v).map(|(&t, &y)| format!("{:.1},{:.1}", sx(t), sy(y))).collect();
            out.push_str(&format!(
                "<polyline fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.4\" points=\"{}\"/>\n",
                pts.join(" ")
            ));
            if panel.series.len() > 1 {
                let (lx, ly) = (x0 + 60.0, y0 + 14.0 + 14.0 * k as f64);
                out.push_str(&format!(
                    "<line x1=\"{lx:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{colour}\" stroke-width=\"2\"/>\
<text x=\"{:.1}\" y=\"{ly:.1}\">{}</text>\n",
                    ly - 4.0, lx + 18.0, ly - 4.0, lx + 22.0, html_escape(label)
                ));
            }
        }
    }
    out.push_str(&format!(
        "<text x=\"8\" y=\"{:.1}\" font-size=\"11\" fill=\"#333\">{}</text>\n</svg>\n",
        hgt - 8.0, html_escape(caption)
    ));
    out
}

/// The communication points of the documentation figure: every 0.5 ms, and every
/// 20 us from 1 ms before to 3 ms after the front reaches G (the sub-millisecond load
/// pulses on the five spheres).
fn figure_times(arrival: f64, stop: f64) -> Vec<f64> {
    let (a, b) = ((arrival - 1e-3).max(0.0), (arrival + 3e-3).min(stop));
    let mut t: Vec<f64> = (0..=((stop / 5e-4).round() as usize)).map(|k| k as f64 * 5e-4).filter(|&t| t < a || t > b).collect();
    t.extend((0..=(((b - a) / 2e-5).round() as usize)).map(|k| a + k as f64 * 2e-5));
    t.sort_by(f64::total_cmp);
    t.dedup_by(|x, y| (*x - *y).abs() < 1e-12);
    t
}

/// The default experiment (model crate, default parameters, hover thrust) as an inline
/// SVG figure with a caption, or a sentence saying why there is none.
fn default_scenario_figure() -> String {
    let p = Parameters::default();
    let stop = DEFAULT_STOP_TIME;
    let arrival = quadblast::model::calculated(&p).arrival_time;
    let times = figure_times(arrival, stop);
    let mut sim = match quadblast::model::Simulation::new(&p, 0.0, [HOVER_THRUST; 4], None, Some(stop)) {
        Ok(s) => s,
        Err(e) => return format!("<p>(No figure: the default scenario does not start: {})</p>\n", html_escape(&e.to_string())),
    };
    let mut rows: Vec<Outputs> = vec![sim.outputs()];
    let mut t_prev = 0.0;
    for &t in &times[1..] {
        if let Err(e) = sim.advance(t - t_prev) {
            return format!("<p>(No figure: the default run failed at t = {t} s: {})</p>\n", html_escape(&e.to_string()));
        }
        t_prev = t;
        rows.push(sim.outputs());
    }
    let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let col = |f: &dyn Fn(&Outputs) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    let r2d = 180.0 / std::f64::consts::PI;
    let (y0, z0) = (p.initial_y, p.initial_z);
    let panels = [
        Panel {
            title: "Blast force on the vehicle (all spheres)",
            ylabel: "|blast force| [kN]",
            series: vec![("|blast force|", "#c0392b", col(&|o| norm(o.blast_force) / 1e3))],
        },
        Panel {
            title: "Blast moment about the body x axis",
            ylabel: "blast_moment_x [N.m]",
            series: vec![("blast_moment_x", "#8e44ad", col(&|o| o.blast_moment[0]))],
        },
        Panel {
            title: "Roll rate and roll angle",
            ylabel: "p [deg/s], roll [deg]",
            series: vec![
                ("p [deg/s]", "#2471a3", col(&|o| o.p * r2d)),
                ("roll [deg]", "#27ae60", col(&|o| o.roll * r2d)),
            ],
        },
        Panel {
            title: "Displacement from the start (NED, z down)",
            ylabel: "displacement [cm]",
            series: vec![
                ("y - y0 (east)", "#d35400", col(&|o| (o.y - y0) * 100.0)),
                ("z - z0 (down)", "#16a085", col(&|o| (o.z - z0) * 100.0)),
            ],
        },
    ];
    let t_ms: Vec<f64> = times.iter().map(|t| t * 1e3).collect();
    let last = rows[rows.len() - 1];
    let caption = format!(
        "Default experiment (model crate, default parameters, hover thrust): 10 kg TNT at t = 0 at the origin, vehicle at (0, 2.5, -4.33) m; front at G at {:.3} ms.",
        arrival * 1e3
    );
    let mut h = String::from("<figure>\n");
    h.push_str(&svg_panels(&t_ms, &panels, &caption));
    h.push_str(&format!(
        "<figcaption>The FMU's default experiment, computed by the model when this page was generated. \
The front reaches the vehicle's centre at {:.3} ms; the peak blast force is {:.2} N and the peak blast moment {:.2} N.m. \
At {} s the vehicle rolls at {:.1} deg/s (roll {:.2} deg) and has moved {:.1} cm east and {:.1} cm up. \
The components not shown (x, pitch, yaw and their rates) stay zero by symmetry: the ray to the charge lies in the body's y-z plane.</figcaption>\n</figure>\n",
        arrival * 1e3,
        last.peak_blast_force,
        last.peak_blast_moment,
        stop,
        last.p * r2d,
        last.roll * r2d,
        (last.y - y0) * 100.0,
        -(last.z - z0) * 100.0
    ));
    h
}

#[cfg(test)]
mod documentation_figure_tests {
    use super::*;

    #[test]
    fn ticks_cover_the_range() {
        assert_eq!(nice_ticks(0.0, 90.0), vec![0.0, 20.0, 40.0, 60.0, 80.0]);
        assert_eq!(nice_ticks(-0.4, 0.4), vec![-0.4, -0.2, 0.0, 0.2, 0.4]);
        assert_eq!(tick_text(-0.0), "0");
        assert_eq!(tick_text(2.5), "2.5");
    }

    #[test]
    fn figure_shows_the_default_run() {
        let times = figure_times(5.194926e-3, 0.09);
        assert!(times.windows(2).all(|w| w[1] > w[0]));
        assert_eq!(times[0], 0.0);
        assert!((times[times.len() - 1] - 0.09).abs() < 1e-12);
        let html = documentation_html();
        assert_eq!(html.matches("<svg").count(), 1);
        // SPEC 6 / 9: the default case's peak blast force (3328.69 N) and arrival time (5.1949 ms).
        assert!(html.contains("the peak blast force is 3328.69 N"), "figure caption");
        assert!(html.contains("front at G at 5.195 ms"));
        assert_eq!(html.matches("<polyline").count(), 6);
    }
}

fn md_escape(text: &str) -> String {
    text.replace('|', "\\|")
}

fn md_table(out: &mut String, header: &[&str], rows: Vec<Vec<String>>) {
    out.push_str(&format!("| {} |\n", header.join(" | ")));
    out.push_str(&format!("|{}\n", "---|".repeat(header.len())));
    for row in rows {
        let cells: Vec<String> = row
            .iter()
            .enumerate()
            .map(|(i, c)| if i == 0 { format!("`{}`", c) } else { md_escape(c) })
            .collect();
        out.push_str(&format!("| {} |\n", cells.join(" | ")));
    }
}

/// The variables of one causality as Markdown rows: name, VR, type, unit, default,
/// description (with the allowed range or the enumeration items).
fn markdown_rows(c: Causality) -> Vec<Vec<String>> {
    of_causality(c)
        .map(|v| {
            let mut description = v.description.to_string();
            let range = v.range_text();
            if v.kind() == Kind::Real && !range.is_empty() {
                description.push_str(&format!(" (allowed: {range})"));
            }
            if let Some(t) = v.enum_type() {
                description.push_str(&format!(" ({})", t.items_text()));
            }
            vec![
                v.name.to_string(),
                v.vr.to_string(),
                v.type_text().to_string(),
                v.unit.unwrap_or("").to_string(),
                start_text(v),
                description,
            ]
        })
        .collect()
}

/// The allowed values of every checked parameter as a Markdown table, parameters with
/// the same range on one row (ranges from `Parameters::range_text`, the same text the
/// refusal message gives).
pub fn refused_table() -> String {
    let mut groups: Vec<(String, Vec<String>)> = Vec::new();
    for name in checked_names() {
        let allowed = Parameters::range_text(name).unwrap_or("").to_string();
        let name = format!("`{name}`");
        match groups.iter_mut().find(|(a, _)| *a == allowed) {
            Some((_, names)) => names.push(name),
            None => groups.push((allowed, vec![name])),
        }
    }
    let mut out = String::from("| parameter | allowed (anything else, NaN and +-Inf are refused) |\n|---|---|\n");
    for (allowed, names) in groups {
        out.push_str(&format!("| {} | {} |\n", names.join(", "), md_escape(&allowed)));
    }
    for (name, refused) in refused_parameter_rows() {
        if Parameters::range_text(&name).is_some() {
            continue;
        }
        // Enumerations read "any integer other than <items> (...)"; the geometry row is
        // worded as what is refused, so it is quoted as it stands.
        let allowed = match refused.strip_prefix("any integer other than ") {
            Some(items) => format!("only {items}"),
            None => format!("refused: {refused}"),
        };
        let name = if name.contains(' ') { name } else { format!("`{name}`") };
        out.push_str(&format!("| {name} | {} |\n", md_escape(&allowed)));
    }
    out
}

/// `docs/variables.md`: every variable of the FMU, the enumerations, the refused values.
pub fn variables_markdown() -> String {
    let md = model_description();
    let mut out = String::from("# QuadBlast.fmu: the variables\n\n");
    out.push_str("<!-- Generated from src/variables.rs by `cargo xtask bless`; do not edit. -->\n\n");
    out.push_str(&format!(
        "Model description version {}, GUID `{}`. Value references are unique across all types and never \
         reused: 1-4 Real inputs, 100-199 Real outputs, 1000-1099 Real parameters, 2000-2099 calculated \
         parameters, 3000-3099 Boolean parameters, 4000-4099 enumeration parameters (read and set with \
         fmi2GetInteger / fmi2SetInteger). Parameters have variability fixed: set them before \
         fmi2ExitInitializationMode, which checks their ranges.\n",
        md.version, md.guid
    ));
    let header = ["name", "VR", "type", "unit", "default", "description"];
    for (title, c) in [
        ("Inputs", Causality::Input),
        ("Outputs", Causality::Output),
        ("Parameters", Causality::Parameter),
        ("Calculated parameters", Causality::CalculatedParameter),
    ] {
        out.push_str(&format!("\n## {title}\n\n"));
        md_table(&mut out, &header, markdown_rows(c));
    }
    out.push_str("\n## Enumerations\n\n");
    let mut rows = Vec::new();
    for t in enum_types() {
        for (i, (name, description)) in t.items.iter().enumerate() {
            rows.push(vec![t.name.to_string(), (i + 1).to_string(), name.to_string(), description.to_string()]);
        }
    }
    md_table(&mut out, &["type", "value", "item", "description"], rows);
    out.push_str("\n## Refused parameter values\n\n");
    out.push_str("fmi2ExitInitializationMode answers fmi2Error, with a message naming the variable, its value and the allowed range:\n\n");
    out.push_str(&refused_table());
    out.push_str("\n## Log categories\n\n");
    md_table(
        &mut out,
        &["category", "description"],
        LOG_CATEGORIES.iter().map(|(n, d)| vec![n.to_string(), d.to_string()]).collect(),
    );
    out
}

#[cfg(test)]
mod markdown_tests {
    use super::*;

    #[test]
    fn refused_table_names_the_ranges() {
        let table = refused_table();
        assert!(table.contains("| `charge_mass` | (0, 1e7] kg |"), "{table}");
        assert!(table.contains("`solver_tolerance`") && table.contains("[1e-14, 1e-3]"), "{table}");
        assert!(table.contains("only 1 = Adaptive, 2 = FixedStep"), "{table}");
        assert!(table.lines().count() > 8, "{table}");
    }

    #[test]
    fn variables_page_lists_every_variable_once() {
        let page = variables_markdown();
        let tables = &page[..page.find("## Enumerations").unwrap()];
        for v in VARIABLES {
            assert_eq!(tables.matches(&format!("| `{}` |", v.name)).count(), 1, "{}", v.name);
        }
        assert!(page.contains("| `thrust_1` | 1 | Real | N | 4.905 |"), "{page}");
        assert!(page.contains("| `blast_model` | 4000 | BlastModel |  | Sadovskiy (1) |"), "{page}");
    }
}
