//! What the measurements say: the Pareto front of time against error, and the cheapest configuration under each
//! error bound.

use glint_scene::ShadingMode;

use super::measure::Measurement;
use super::scenes::Group;

/// Error bounds of the summary, 1/255 units, judged on the 99th percentile.
pub const BOUNDS: [f64; 4] = [1.0, 2.0, 4.0, 8.0];

/// For each measurement, whether it is on its group's Pareto front: no other configuration of the group is at
/// least as fast and at least as accurate (RMSE) and strictly better in one of the two.
pub fn pareto_front(measurements: &[Measurement]) -> Vec<bool> {
    measurements
        .iter()
        .map(|m| {
            !measurements.iter().any(|o| {
                o.config.group == m.config.group
                    && o.frame_ms <= m.frame_ms
                    && o.error.rmse() <= m.error.rmse()
                    && (o.frame_ms < m.frame_ms || o.error.rmse() < m.error.rmse())
            })
        })
        .collect()
}

/// The fastest measurement of `group` (in `mode`, or any mode for `None`) whose p99 error is at most `bound`.
pub fn cheapest<'a>(
    measurements: &'a [Measurement],
    group: &Group,
    mode: Option<ShadingMode>,
    bound: f64,
) -> Option<&'a Measurement> {
    measurements
        .iter()
        .filter(|m| m.config.group == *group && mode.is_none_or(|mode| m.config.mode == mode))
        .filter(|m| m.error.p99 <= bound)
        .min_by(|a, b| a.frame_ms.total_cmp(&b.frame_ms))
}

/// The most accurate measurement of `group` in `mode` (lowest p99, then lowest RMSE).
pub fn most_accurate<'a>(measurements: &'a [Measurement], group: &Group, mode: ShadingMode) -> Option<&'a Measurement> {
    measurements
        .iter()
        .filter(|m| m.config.group == *group && m.config.mode == mode)
        .min_by(|a, b| {
            a.error
                .p99
                .total_cmp(&b.error.p99)
                .then(a.error.rmse().total_cmp(&b.error.rmse()))
        })
}

/// The mode's display name: "Flat", "Gouraud", "Phong".
pub fn mode_title(mode: ShadingMode) -> &'static str {
    match mode {
        ShadingMode::Flat => "Flat",
        ShadingMode::Gouraud => "Gouraud",
        ShadingMode::Phong => "Phong",
    }
}

/// `a×b`.
pub fn tessellation_text((a, b): (u32, u32)) -> String {
    format!("{a}×{b}")
}

/// One sentence per bound for `group`: the cheapest configuration of each mode whose p99 is within it, e.g.
/// "p99 ≤ 2/255: Phong at 32×16, 1.9 ms; Gouraud needs 256×128, 4.1 ms; Flat never (best 7/255 at 512×256)".
pub fn bound_sentences(measurements: &[Measurement], group: &Group) -> Vec<String> {
    BOUNDS
        .iter()
        .map(|&bound| {
            let mut parts: Vec<(f64, String)> = Vec::new();
            for mode in ShadingMode::ALL {
                match cheapest(measurements, group, Some(mode), bound) {
                    Some(m) => parts.push((
                        m.frame_ms,
                        format!(
                            "{} at {}, {:.2} ms",
                            mode_title(mode),
                            tessellation_text(m.config.tessellation),
                            m.frame_ms
                        ),
                    )),
                    None => {
                        let best = most_accurate(measurements, group, mode).map_or(String::new(), |m| {
                            format!(
                                " (best p99 {}/255 at {})",
                                m.error.p99,
                                tessellation_text(m.config.tessellation)
                            )
                        });
                        parts.push((f64::INFINITY, format!("{} never{best}", mode_title(mode))));
                    }
                }
            }
            parts.sort_by(|a, b| a.0.total_cmp(&b.0));
            let list: Vec<String> = parts
                .into_iter()
                .enumerate()
                .map(|(i, (time, text))| {
                    if i == 0 || time.is_infinite() {
                        text
                    } else {
                        text.replacen(" at ", " needs ", 1)
                    }
                })
                .collect();
            format!("p99 ≤ {bound}/255 on the {group}: {}", list.join("; "))
        })
        .collect()
}
