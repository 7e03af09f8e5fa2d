//! The documentation's figures: SVG panels over a shared time axis, and QuadBlast's
//! default experiment run by the model crate.

use super::html_escape;
use quadblast::model::params::HOVER_THRUST;
use quadblast::model::{Outputs, Parameters};
use quadblast::variables::DEFAULT_STOP_TIME;

/// One panel of the documentation figure: title, y-axis label, series (label, colour, values).
pub(super) struct Panel {
    pub(super) title: &'static str,
    pub(super) ylabel: &'static str,
    pub(super) series: Vec<(&'static str, &'static str, Vec<f64>)>,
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
pub(super) fn svg_panels(t_ms: &[f64], panels: &[Panel], caption: &str) -> String {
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
pub(super) fn default_scenario_figure() -> String {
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
        let html = super::super::documentation_html();
        assert_eq!(html.matches("<svg").count(), 1);
        // SPEC 6 / 9: the default case's peak blast force (3328.69 N) and arrival time (5.1949 ms).
        assert!(html.contains("the peak blast force is 3328.69 N"), "figure caption");
        assert!(html.contains("front at G at 5.195 ms"));
        assert_eq!(html.matches("<polyline").count(), 6);
    }
}

