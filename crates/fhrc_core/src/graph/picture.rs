//! SVG pictures of plans (thesis Figs. 5.7, 5.9).
//!
//! A top view of the board in the object frame (x to the right, y up), each forceful operation drawn
//! at its position with a mark by kind and coloured by the plan step (configuration) that covers it,
//! the grippers of every step at the board edge, arrows for the regrasps between consecutive steps,
//! a legend with one line per step and a title with the regrasp count. The SVG text is written by
//! hand; the picture takes plain numbers so it does not depend on the planners.

use std::fmt::Write;

use serde::{Deserialize, Serialize};

use crate::stability::Side;

/// A gripper whose position changes by more than this (metres) between consecutive steps moves,
/// i.e. is regrasped, and gets an arrow.
pub const MOVE_TOLERANCE: f64 = 1e-3;

/// Distinguishable colours (Tableau 10), one per plan step, cycling.
pub const PALETTE: [&str; 10] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf",
];

/// Room in pixels around the board for the grippers and their labels.
const BOARD_PAD_PX: f64 = 30.0;
/// Height in pixels of the title line.
const TITLE_PX: f64 = 22.0;
/// Length (along the edge normal) and width of a grasp bar in pixels.
const GRIPPER_LEN_PX: f64 = 16.0;
const GRIPPER_WIDTH_PX: f64 = 7.0;
/// How far a grasp bar reaches onto the board, in pixels.
const GRIPPER_OVERLAP_PX: f64 = 4.0;

/// The board seen from above, centred at the object-frame origin (as `task::Shape::Box`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum BoardOutline {
    /// A box board with edge lengths `size_x`, `size_y` (metres), drawn as a rectangle.
    Box {
        /// Edge length along object x.
        size_x: f64,
        /// Edge length along object y.
        size_y: f64,
    },
    /// A round board of `radius` (metres), drawn as a circle.
    Round {
        /// Radius of the board.
        radius: f64,
    },
}

/// The kind of an operation, which picks its mark.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OperationMark {
    /// A short segment along the cutting direction, or a dot without one.
    Cutting,
    /// A hollow circle.
    Drilling,
    /// A cross.
    Puncturing,
    /// A hollow square.
    Inserting,
    /// A diamond.
    Other,
}

/// One operation of the plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PictureOperation {
    /// Position (x, y) in the object frame, metres.
    pub position: [f64; 2],
    /// Cutting direction (x, y) in the object frame; need not be normalised.
    #[serde(default)]
    pub direction: Option<[f64; 2]>,
    /// Which mark to draw.
    pub mark: OperationMark,
    /// Index into [`PlanPicture::steps`] of the step that covers the operation.
    pub step: usize,
}

/// How a gripper holds the board.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GripperMark {
    /// A grasp at the board edge, drawn as a bar across the edge.
    Grasp,
    /// A press on the board, drawn as a filled circle.
    Press,
}

/// One gripper of a step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PictureGripper {
    /// Which arm.
    pub side: Side,
    /// Contact position (x, y) in the object frame, metres.
    pub position: [f64; 2],
    /// Grasp or press.
    pub mark: GripperMark,
}

/// One plan step (configuration q_k): the grippers that hold the board.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PictureStep {
    /// The grippers of the step, at most one per side is expected.
    pub grippers: Vec<PictureGripper>,
    /// Name in the legend; empty means `q1`, `q2`, ... by position.
    #[serde(default)]
    pub label: String,
}

/// A plan to draw: the board, the operations and the steps that cover them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanPicture {
    /// Task name, shown in the title line.
    pub title: String,
    /// The board.
    pub outline: BoardOutline,
    /// The operations in task order (numbered from 1 in the picture).
    pub operations: Vec<PictureOperation>,
    /// The plan steps in order.
    pub steps: Vec<PictureStep>,
    /// Number of regrasps of the plan, shown in the title line.
    pub regrasps: u32,
}

/// Sizes of the picture in pixels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PictureStyle {
    /// Total width of the SVG; the board is scaled to fit.
    pub width_px: f64,
    /// Empty border around everything.
    pub margin_px: f64,
    /// Half size of an operation mark.
    pub mark_px: f64,
    /// Font size of labels; the title is 1.3 times larger.
    pub font_px: f64,
    /// Height of one legend line.
    pub legend_line_px: f64,
}

impl Default for PictureStyle {
    fn default() -> Self {
        Self {
            width_px: 640.0,
            margin_px: 20.0,
            mark_px: 4.0,
            font_px: 11.0,
            legend_line_px: 16.0,
        }
    }
}

/// Bad input to [`PlanPicture::to_svg`]; `field` names the offending field (e.g.
/// `operations[3].position`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PictureError {
    /// A number is NaN or infinite.
    #[error("{field} is {value}, not a finite number")]
    NonFinite {
        /// Path of the offending field.
        field: String,
        /// The offending value.
        value: f64,
    },
    /// An operation names a step the plan does not have.
    #[error("{field} is {step}, but the plan has {steps} steps")]
    StepOutOfRange {
        /// Path of the offending field.
        field: String,
        /// The offending step index.
        step: usize,
        /// Number of steps of the plan.
        steps: usize,
    },
    /// A size that must be positive is zero or negative.
    #[error("{field} is {value}, but must be positive")]
    NonPositive {
        /// Path of the offending field.
        field: String,
        /// The offending value.
        value: f64,
    },
    /// The width leaves no room for the board after margins and padding.
    #[error("style.width_px is {width_px}, but the picture needs more than {min_px} px")]
    TooNarrow {
        /// The requested width.
        width_px: f64,
        /// Width taken by margins and padding alone.
        min_px: f64,
    },
}

impl PlanPicture {
    /// Draws the plan as an SVG document (thesis Figs. 5.7, 5.9).
    ///
    /// The board and every position are scaled uniformly to fit `style.width_px`; the height follows
    /// from the board's aspect ratio and the number of legend lines. Object +y is drawn up. Between
    /// steps k and k+1, each side whose gripper appears in both and moves by more than
    /// [`MOVE_TOLERANCE`] gets one arrow (one `marker-end`).
    ///
    /// # Errors
    /// [`PictureError`] for non-finite numbers, a step index out of range, a non-positive board size
    /// or style size, or a width too small for the margins.
    ///
    /// # Complexity
    /// O(m + s·g) for m operations, s steps and g grippers per step.
    pub fn to_svg(&self, style: &PictureStyle) -> Result<String, PictureError> {
        self.validate()?;
        validate_style(style)?;
        let frame = Frame::new(self, style)?;
        let mut svg = String::new();
        self.write_document(&mut svg, &frame, style)
            .expect("writing to a String cannot fail");
        Ok(svg)
    }

    fn validate(&self) -> Result<(), PictureError> {
        match self.outline {
            BoardOutline::Box { size_x, size_y } => {
                require_positive("outline.size_x", size_x)?;
                require_positive("outline.size_y", size_y)?;
            }
            BoardOutline::Round { radius } => require_positive("outline.radius", radius)?,
        }
        for (i, op) in self.operations.iter().enumerate() {
            require_finite_pair(&format!("operations[{i}].position"), op.position)?;
            if let Some(direction) = op.direction {
                require_finite_pair(&format!("operations[{i}].direction"), direction)?;
            }
            if op.step >= self.steps.len() {
                return Err(PictureError::StepOutOfRange {
                    field: format!("operations[{i}].step"),
                    step: op.step,
                    steps: self.steps.len(),
                });
            }
        }
        for (k, step) in self.steps.iter().enumerate() {
            for (g, gripper) in step.grippers.iter().enumerate() {
                let field = format!("steps[{k}].grippers[{g}].position");
                require_finite_pair(&field, gripper.position)?;
            }
        }
        Ok(())
    }

    fn write_document(
        &self,
        svg: &mut String,
        frame: &Frame,
        style: &PictureStyle,
    ) -> std::fmt::Result {
        let height = frame.legend_top + self.steps.len() as f64 * style.legend_line_px;
        let height = height + style.margin_px;
        writeln!(
            svg,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{height:.0}" viewBox="0 0 {w:.0} {height:.0}" font-family="sans-serif" font-size="{f}">"#,
            w = style.width_px,
            f = style.font_px,
        )?;
        self.write_defs(svg)?;
        writeln!(
            svg,
            r#"<rect x="0" y="0" width="100%" height="100%" fill="white"/>"#
        )?;
        self.write_title(svg, style)?;
        self.write_board(svg, frame)?;
        self.write_operations(svg, frame, style)?;
        self.write_arrows(svg, frame)?;
        self.write_grippers(svg, frame, style)?;
        self.write_legend(svg, frame, style)?;
        svg.push_str("</svg>\n");
        Ok(())
    }

    fn write_defs(&self, svg: &mut String) -> std::fmt::Result {
        svg.push_str("<defs>\n");
        for k in 0..self.steps.len().min(PALETTE.len()) {
            writeln!(
                svg,
                r#"<marker id="arrow{k}" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="{c}"/></marker>"#,
                c = step_colour(k),
            )?;
        }
        svg.push_str("</defs>\n");
        Ok(())
    }

    fn write_title(&self, svg: &mut String, style: &PictureStyle) -> std::fmt::Result {
        let plural = if self.regrasps == 1 { "" } else { "s" };
        writeln!(
            svg,
            r#"<text class="title" x="{x:.1}" y="{y:.1}" font-size="{f:.1}" font-weight="bold">{t} ({n} regrasp{plural})</text>"#,
            x = style.margin_px,
            y = style.margin_px + style.font_px * 1.3,
            f = style.font_px * 1.3,
            t = escape_xml(&self.title),
            n = self.regrasps,
        )
    }

    fn write_board(&self, svg: &mut String, frame: &Frame) -> std::fmt::Result {
        let attributes = r##"class="board" fill="#f3ead8" stroke="#333" stroke-width="1.5""##;
        match self.outline {
            BoardOutline::Box { size_x, size_y } => {
                let (x, y) = frame.px([-size_x / 2.0, size_y / 2.0]);
                writeln!(
                    svg,
                    r#"<rect {attributes} x="{x:.1}" y="{y:.1}" width="{w:.1}" height="{h:.1}"/>"#,
                    w = size_x * frame.scale,
                    h = size_y * frame.scale,
                )
            }
            BoardOutline::Round { radius } => {
                let (cx, cy) = frame.px([0.0, 0.0]);
                writeln!(
                    svg,
                    r#"<circle {attributes} cx="{cx:.1}" cy="{cy:.1}" r="{r:.1}"/>"#,
                    r = radius * frame.scale,
                )
            }
        }
    }

    fn write_operations(
        &self,
        svg: &mut String,
        frame: &Frame,
        style: &PictureStyle,
    ) -> std::fmt::Result {
        for op in &self.operations {
            write_operation_mark(svg, frame, style, op)?;
        }
        let offset = style.mark_px + 2.0;
        for (i, op) in self.operations.iter().enumerate() {
            let (x, y) = frame.px(op.position);
            writeln!(
                svg,
                r##"<text class="op-label" x="{x:.1}" y="{y:.1}" font-size="{f:.1}" fill="#222">{n}</text>"##,
                x = x + offset,
                y = y - offset,
                f = style.font_px * 0.8,
                n = i + 1,
            )?;
        }
        Ok(())
    }

    /// One arrow per side whose gripper moves between consecutive steps (the regrasps).
    fn write_arrows(&self, svg: &mut String, frame: &Frame) -> std::fmt::Result {
        for (k, pair) in self.steps.windows(2).enumerate() {
            for old in &pair[0].grippers {
                let Some(new) = pair[1].grippers.iter().find(|g| g.side == old.side) else {
                    continue;
                };
                if distance(old.position, new.position) <= MOVE_TOLERANCE {
                    continue;
                }
                let ((x1, y1), (x2, y2)) =
                    shortened(frame.px(old.position), frame.px(new.position));
                writeln!(
                    svg,
                    r#"<line class="regrasp" x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{c}" stroke-width="1.5" stroke-dasharray="5,3" marker-end="url(#arrow{m})"/>"#,
                    c = step_colour(k + 1),
                    m = (k + 1) % PALETTE.len(),
                )?;
            }
        }
        Ok(())
    }

    /// Every step's gripper shapes, then one label per held position listing the steps ("L1, L2").
    fn write_grippers(
        &self,
        svg: &mut String,
        frame: &Frame,
        style: &PictureStyle,
    ) -> std::fmt::Result {
        let mut labels: Vec<GripperLabel> = Vec::new();
        for (k, step) in self.steps.iter().enumerate() {
            for gripper in &step.grippers {
                let normal = self.outline.outward_normal(gripper.position);
                write_gripper_shape(svg, frame, style, gripper, normal, step_colour(k))?;
                let text = format!("{}{}", side_letter(gripper.side), k + 1);
                match labels.iter_mut().find(|l| {
                    l.side == gripper.side
                        && distance(l.position, gripper.position) <= MOVE_TOLERANCE
                }) {
                    Some(label) => label.text.push_str(&format!(", {text}")),
                    None => labels.push(GripperLabel {
                        side: gripper.side,
                        position: gripper.position,
                        normal,
                        colour: step_colour(k),
                        text,
                    }),
                }
            }
        }
        for label in &labels {
            label.write(svg, frame)?;
        }
        Ok(())
    }

    fn write_legend(
        &self,
        svg: &mut String,
        frame: &Frame,
        style: &PictureStyle,
    ) -> std::fmt::Result {
        let swatch = style.font_px * 0.8;
        for k in 0..self.steps.len() {
            let y = frame.legend_top + k as f64 * style.legend_line_px;
            writeln!(
                svg,
                r#"<rect class="legend-swatch" x="{x:.1}" y="{sy:.1}" width="{swatch:.1}" height="{swatch:.1}" fill="{c}"/>"#,
                x = style.margin_px,
                sy = y - swatch,
                c = step_colour(k),
            )?;
            writeln!(
                svg,
                r#"<text class="legend" x="{x:.1}" y="{y:.1}">{t}</text>"#,
                x = style.margin_px + swatch + 6.0,
                t = escape_xml(&self.legend_line(k)),
            )?;
        }
        Ok(())
    }

    /// The legend text of step `k`, e.g. `q1: operations 1-8, left+right grasp`.
    pub fn legend_line(&self, k: usize) -> String {
        let step = &self.steps[k];
        let name = if step.label.is_empty() {
            format!("q{}", k + 1)
        } else {
            step.label.clone()
        };
        let covered: Vec<usize> = (0..self.operations.len())
            .filter(|&i| self.operations[i].step == k)
            .collect();
        let operations = match covered.len() {
            0 => "no operations".to_owned(),
            1 => format!("operation {}", number_ranges(&covered)),
            _ => format!("operations {}", number_ranges(&covered)),
        };
        format!(
            "{name}: {operations}, {}",
            describe_grippers(&step.grippers)
        )
    }
}

/// Maps object-frame metres to SVG pixels (y flipped) and places the legend.
#[derive(Debug, Clone, Copy)]
struct Frame {
    /// Pixels per metre.
    scale: f64,
    /// Object-frame minimum x and maximum y of the drawn extent.
    min_x: f64,
    max_y: f64,
    /// Pixel position of (min_x, max_y).
    left_px: f64,
    top_px: f64,
    /// Baseline of the first legend line.
    legend_top: f64,
}

impl Frame {
    fn new(plan: &PlanPicture, style: &PictureStyle) -> Result<Self, PictureError> {
        let (min, max) = plan.extent();
        let min_px = 2.0 * (style.margin_px + BOARD_PAD_PX);
        let available = style.width_px - min_px;
        if available <= 0.0 {
            return Err(PictureError::TooNarrow {
                width_px: style.width_px,
                min_px,
            });
        }
        let scale = available / (max[0] - min[0]);
        let top_px = style.margin_px + TITLE_PX + style.font_px + BOARD_PAD_PX;
        let bottom_px = top_px + (max[1] - min[1]) * scale + BOARD_PAD_PX;
        Ok(Self {
            scale,
            min_x: min[0],
            max_y: max[1],
            left_px: style.margin_px + BOARD_PAD_PX,
            top_px,
            legend_top: bottom_px + style.legend_line_px,
        })
    }

    fn px(&self, p: [f64; 2]) -> (f64, f64) {
        (
            self.left_px + (p[0] - self.min_x) * self.scale,
            self.top_px + (self.max_y - p[1]) * self.scale,
        )
    }
}

impl PlanPicture {
    /// Bounding box of the board, the operations and the grippers in the object frame.
    fn extent(&self) -> ([f64; 2], [f64; 2]) {
        let (hx, hy) = self.outline.half_extent();
        let mut min = [-hx, -hy];
        let mut max = [hx, hy];
        let grippers = self.steps.iter().flat_map(|s| &s.grippers);
        let points = self
            .operations
            .iter()
            .map(|o| o.position)
            .chain(grippers.map(|g| g.position));
        for p in points {
            for axis in 0..2 {
                min[axis] = min[axis].min(p[axis]);
                max[axis] = max[axis].max(p[axis]);
            }
        }
        (min, max)
    }
}

impl BoardOutline {
    fn half_extent(&self) -> (f64, f64) {
        match *self {
            Self::Box { size_x, size_y } => (size_x / 2.0, size_y / 2.0),
            Self::Round { radius } => (radius, radius),
        }
    }

    /// Unit outward normal of the edge nearest to `p` (object frame).
    fn outward_normal(&self, p: [f64; 2]) -> [f64; 2] {
        let sign = |v: f64| if v < 0.0 { -1.0 } else { 1.0 };
        match *self {
            Self::Box { size_x, size_y } => {
                if size_x / 2.0 - p[0].abs() <= size_y / 2.0 - p[1].abs() {
                    [sign(p[0]), 0.0]
                } else {
                    [0.0, sign(p[1])]
                }
            }
            Self::Round { .. } => {
                let norm = p[0].hypot(p[1]);
                if norm > 0.0 {
                    [p[0] / norm, p[1] / norm]
                } else {
                    [1.0, 0.0]
                }
            }
        }
    }
}

/// A gripper label at one held position, collecting the steps that hold it.
struct GripperLabel {
    side: Side,
    position: [f64; 2],
    normal: [f64; 2],
    colour: &'static str,
    text: String,
}

impl GripperLabel {
    fn write(&self, svg: &mut String, frame: &Frame) -> std::fmt::Result {
        let (x, y) = frame.px(self.position);
        // Beside the bar on a left/right edge (growing outwards), beyond it elsewhere.
        let (anchor, reach) = match self.normal[0] {
            nx if nx < -0.5 => ("end", GRIPPER_LEN_PX),
            nx if nx > 0.5 => ("start", GRIPPER_LEN_PX),
            _ => ("middle", GRIPPER_LEN_PX + 8.0),
        };
        writeln!(
            svg,
            r#"<text class="gripper-label" x="{x:.1}" y="{y:.1}" fill="{c}" font-weight="bold" text-anchor="{anchor}" dominant-baseline="central">{t}</text>"#,
            x = x + self.normal[0] * reach,
            y = y - self.normal[1] * reach,
            c = self.colour,
            t = escape_xml(&self.text),
        )
    }
}

fn write_operation_mark(
    svg: &mut String,
    frame: &Frame,
    style: &PictureStyle,
    op: &PictureOperation,
) -> std::fmt::Result {
    let (x, y) = frame.px(op.position);
    let s = style.mark_px;
    let c = step_colour(op.step);
    let stroke = format!(r#"fill="none" stroke="{c}" stroke-width="1.5""#);
    match op.mark {
        OperationMark::Cutting => match op.direction.and_then(unit) {
            Some([dx, dy]) => {
                let (ex, ey) = (dx * 1.5 * s, -dy * 1.5 * s);
                writeln!(
                    svg,
                    r#"<line class="op" x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{c}" stroke-width="2.5" stroke-linecap="round"/>"#,
                    x - ex,
                    y - ey,
                    x + ex,
                    y + ey,
                )
            }
            None => writeln!(
                svg,
                r#"<circle class="op" cx="{x:.1}" cy="{y:.1}" r="{r:.1}" fill="{c}"/>"#,
                r = s * 0.6,
            ),
        },
        OperationMark::Drilling => writeln!(
            svg,
            r#"<circle class="op" cx="{x:.1}" cy="{y:.1}" r="{s:.1}" {stroke}/>"#
        ),
        OperationMark::Puncturing => writeln!(
            svg,
            r#"<path class="op" d="M{:.1},{:.1} L{:.1},{:.1} M{:.1},{:.1} L{:.1},{:.1}" {stroke}/>"#,
            x - s,
            y - s,
            x + s,
            y + s,
            x - s,
            y + s,
            x + s,
            y - s,
        ),
        OperationMark::Inserting => writeln!(
            svg,
            r#"<rect class="op" x="{:.1}" y="{:.1}" width="{w:.1}" height="{w:.1}" {stroke}/>"#,
            x - s,
            y - s,
            w = 2.0 * s,
        ),
        OperationMark::Other => writeln!(
            svg,
            r#"<path class="op" d="M{x:.1},{:.1} L{:.1},{y:.1} L{x:.1},{:.1} L{:.1},{y:.1} z" {stroke}/>"#,
            y - s,
            x + s,
            y + s,
            x - s,
        ),
    }
}

/// A grasp as a bar across the edge along the outward normal, a press as a filled circle.
fn write_gripper_shape(
    svg: &mut String,
    frame: &Frame,
    style: &PictureStyle,
    gripper: &PictureGripper,
    normal: [f64; 2],
    colour: &str,
) -> std::fmt::Result {
    let (x, y) = frame.px(gripper.position);
    match gripper.mark {
        GripperMark::Press => writeln!(
            svg,
            r##"<circle class="gripper" cx="{x:.1}" cy="{y:.1}" r="{r:.1}" fill="{colour}" stroke="#222"/>"##,
            r = style.mark_px * 1.5,
        ),
        GripperMark::Grasp => {
            let shift = GRIPPER_LEN_PX / 2.0 - GRIPPER_OVERLAP_PX;
            let (cx, cy) = (x + normal[0] * shift, y - normal[1] * shift);
            // `+ 0.0` turns -0 into 0 for tidy output.
            let degrees = -normal[1].atan2(normal[0]).to_degrees() + 0.0;
            writeln!(
                svg,
                r##"<rect class="gripper" x="{:.1}" y="{:.1}" width="{GRIPPER_LEN_PX:.1}" height="{GRIPPER_WIDTH_PX:.1}" transform="rotate({degrees:.1} {cx:.1} {cy:.1})" fill="{colour}" stroke="#222"/>"##,
                cx - GRIPPER_LEN_PX / 2.0,
                cy - GRIPPER_WIDTH_PX / 2.0,
            )
        }
    }
}

/// The segment from `a` to `b` in pixels, shortened at both ends so the arrowhead is not hidden
/// under the gripper it points at; short segments are kept whole.
fn shortened(a: (f64, f64), b: (f64, f64)) -> ((f64, f64), (f64, f64)) {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let length = dx.hypot(dy);
    if length <= 3.0 * GRIPPER_WIDTH_PX {
        return (a, b);
    }
    let (ux, uy) = (
        dx / length * GRIPPER_WIDTH_PX,
        dy / length * GRIPPER_WIDTH_PX,
    );
    ((a.0 + ux, a.1 + uy), (b.0 - ux, b.1 - uy))
}

fn validate_style(style: &PictureStyle) -> Result<(), PictureError> {
    require_positive("style.width_px", style.width_px)?;
    require_finite("style.margin_px", style.margin_px)?;
    if style.margin_px < 0.0 {
        return Err(PictureError::NonPositive {
            field: "style.margin_px".to_owned(),
            value: style.margin_px,
        });
    }
    require_positive("style.mark_px", style.mark_px)?;
    require_positive("style.font_px", style.font_px)?;
    require_positive("style.legend_line_px", style.legend_line_px)
}

fn require_finite(field: &str, value: f64) -> Result<(), PictureError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(PictureError::NonFinite {
            field: field.to_owned(),
            value,
        })
    }
}

fn require_finite_pair(field: &str, pair: [f64; 2]) -> Result<(), PictureError> {
    pair.iter().try_for_each(|&v| require_finite(field, v))
}

fn require_positive(field: &str, value: f64) -> Result<(), PictureError> {
    require_finite(field, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(PictureError::NonPositive {
            field: field.to_owned(),
            value,
        })
    }
}

/// The palette colour of step `k`, cycling.
fn step_colour(k: usize) -> &'static str {
    PALETTE[k % PALETTE.len()]
}

fn side_letter(side: Side) -> char {
    match side {
        Side::Left => 'L',
        Side::Right => 'R',
    }
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn unit(v: [f64; 2]) -> Option<[f64; 2]> {
    let norm = v[0].hypot(v[1]);
    (norm > 1e-12).then(|| [v[0] / norm, v[1] / norm])
}

/// One-based numbers of the sorted zero-based `indices` as ranges: `1-3, 7, 9-10`.
fn number_ranges(indices: &[usize]) -> String {
    let mut parts = Vec::new();
    let mut i = 0;
    while i < indices.len() {
        let mut j = i;
        while j + 1 < indices.len() && indices[j + 1] == indices[j] + 1 {
            j += 1;
        }
        parts.push(if i == j {
            format!("{}", indices[i] + 1)
        } else {
            format!("{}-{}", indices[i] + 1, indices[j] + 1)
        });
        i = j + 1;
    }
    parts.join(", ")
}

/// `left+right grasp`, `left grasp + right press`, or `no grippers`.
fn describe_grippers(grippers: &[PictureGripper]) -> String {
    let mark_name = |m: GripperMark| match m {
        GripperMark::Grasp => "grasp",
        GripperMark::Press => "press",
    };
    match grippers.first() {
        None => "no grippers".to_owned(),
        Some(first) if grippers.iter().all(|g| g.mark == first.mark) => {
            let sides: Vec<&str> = grippers.iter().map(|g| g.side.name()).collect();
            format!("{} {}", sides.join("+"), mark_name(first.mark))
        }
        Some(_) => grippers
            .iter()
            .map(|g| format!("{} {}", g.side.name(), mark_name(g.mark)))
            .collect::<Vec<_>>()
            .join(" + "),
    }
}

/// Escapes `& < > " '` for XML text and attribute values.
pub fn escape_xml(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            _ => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grasp(side: Side, x: f64, y: f64) -> PictureGripper {
        PictureGripper {
            side,
            position: [x, y],
            mark: GripperMark::Grasp,
        }
    }

    fn op(x: f64, y: f64, mark: OperationMark, step: usize) -> PictureOperation {
        PictureOperation {
            position: [x, y],
            direction: None,
            mark,
            step,
        }
    }

    /// Three steps on a 0.6 x 0.4 board: left moves once (q1 -> q2), right twice.
    fn three_step_plan() -> PlanPicture {
        let steps = vec![
            vec![grasp(Side::Left, -0.3, 0.1), grasp(Side::Right, 0.3, 0.1)],
            vec![grasp(Side::Left, -0.3, -0.1), grasp(Side::Right, 0.3, -0.1)],
            vec![grasp(Side::Left, -0.3, -0.1), grasp(Side::Right, 0.1, -0.2)],
        ];
        let mut cut = op(0.1, 0.0, OperationMark::Cutting, 2);
        cut.direction = Some([1.0, 1.0]);
        PlanPicture {
            title: "V-puncturing".to_owned(),
            outline: BoardOutline::Box {
                size_x: 0.6,
                size_y: 0.4,
            },
            operations: vec![
                op(-0.1, 0.1, OperationMark::Puncturing, 0),
                op(0.0, 0.1, OperationMark::Puncturing, 0),
                op(0.0, -0.1, OperationMark::Drilling, 1),
                op(0.05, -0.1, OperationMark::Inserting, 1),
                cut,
                op(0.1, 0.1, OperationMark::Other, 2),
                op(0.15, 0.0, OperationMark::Cutting, 2),
            ],
            steps: steps
                .into_iter()
                .map(|grippers| PictureStep {
                    grippers,
                    label: String::new(),
                })
                .collect(),
            regrasps: 3,
        }
    }

    fn svg_of(plan: &PlanPicture) -> String {
        plan.to_svg(&PictureStyle::default()).unwrap()
    }

    /// Checks that tags nest: every `<name ...>` is closed by `</name>` in order.
    fn tags_balanced(svg: &str) -> bool {
        let mut stack: Vec<&str> = Vec::new();
        for piece in svg.split('<').skip(1) {
            let Some(end) = piece.find('>') else {
                return false;
            };
            let tag = &piece[..end];
            if let Some(name) = tag.strip_prefix('/') {
                if stack.pop() != Some(name.trim()) {
                    return false;
                }
            } else if !tag.ends_with('/') {
                stack.push(tag.split_whitespace().next().unwrap_or(""));
            }
        }
        stack.is_empty()
    }

    /// The lines that draw an operation mark (`class="op"`), in operation order.
    fn op_lines(svg: &str) -> Vec<&str> {
        svg.lines()
            .filter(|l| l.contains(r#"class="op""#))
            .collect()
    }

    /// The numeric attribute `name` of the element on `line`.
    fn attribute(line: &str, name: &str) -> f64 {
        let start = line.find(&format!(r#" {name}=""#)).unwrap() + name.len() + 3;
        let rest = &line[start..];
        rest[..rest.find('"').unwrap()].parse().unwrap()
    }

    #[test]
    fn svg_is_well_formed() {
        let svg = svg_of(&three_step_plan());
        assert!(svg.starts_with("<svg"));
        assert!(svg.trim_end().ends_with("</svg>"));
        assert!(tags_balanced(&svg), "{svg}");
    }

    #[test]
    fn every_operation_has_one_mark_in_its_step_colour() {
        let plan = three_step_plan();
        let svg = svg_of(&plan);
        let marks = op_lines(&svg);
        assert_eq!(marks.len(), plan.operations.len());
        for (line, op) in marks.iter().zip(&plan.operations) {
            assert!(line.contains(step_colour(op.step)), "{line}");
        }
    }

    #[test]
    fn arrows_only_where_grippers_move() {
        let svg = svg_of(&three_step_plan());
        assert_eq!(svg.matches("marker-end").count(), 3);
    }

    #[test]
    fn unchanged_grippers_get_no_arrow() {
        let mut plan = three_step_plan();
        plan.steps[1] = plan.steps[0].clone();
        plan.steps[2] = plan.steps[0].clone();
        assert_eq!(svg_of(&plan).matches("marker-end").count(), 0);
    }

    #[test]
    fn object_y_up_is_drawn_above_the_centre() {
        let mut plan = three_step_plan();
        plan.operations = vec![
            op(0.0, 0.15, OperationMark::Drilling, 0),
            op(0.0, 0.0, OperationMark::Drilling, 0),
            op(0.2, 0.0, OperationMark::Drilling, 0),
        ];
        let svg = svg_of(&plan);
        let marks = op_lines(&svg);
        assert!(attribute(marks[0], "cy") < attribute(marks[1], "cy"));
        assert!(attribute(marks[2], "cx") > attribute(marks[1], "cx"));
    }

    #[test]
    fn board_fits_the_width() {
        let plan = three_step_plan();
        let style = PictureStyle {
            width_px: 400.0,
            ..PictureStyle::default()
        };
        let svg = plan.to_svg(&style).unwrap();
        let board = svg
            .lines()
            .find(|l| l.contains(r#"class="board""#))
            .unwrap();
        let right = attribute(board, "x") + attribute(board, "width");
        assert!(attribute(board, "x") >= style.margin_px);
        assert!(right <= style.width_px - style.margin_px);
    }

    #[test]
    fn nan_position_is_an_error_naming_the_field() {
        let mut plan = three_step_plan();
        plan.operations[3].position[1] = f64::NAN;
        let error = plan.to_svg(&PictureStyle::default()).unwrap_err();
        assert!(matches!(error, PictureError::NonFinite { .. }));
        assert!(
            error
                .to_string()
                .starts_with("operations[3].position is NaN")
        );
    }

    #[test]
    fn step_index_out_of_range_is_an_error() {
        let mut plan = three_step_plan();
        plan.operations[1].step = 3;
        let error = plan.to_svg(&PictureStyle::default()).unwrap_err();
        assert_eq!(
            error,
            PictureError::StepOutOfRange {
                field: "operations[1].step".to_owned(),
                step: 3,
                steps: 3
            }
        );
    }

    #[test]
    fn non_positive_board_is_an_error() {
        let mut plan = three_step_plan();
        plan.outline = BoardOutline::Round { radius: 0.0 };
        let error = plan.to_svg(&PictureStyle::default()).unwrap_err();
        assert!(error.to_string().starts_with("outline.radius is 0"));
    }

    #[test]
    fn text_is_escaped() {
        let mut plan = three_step_plan();
        plan.title = r#"cut <A> & "B""#.to_owned();
        plan.steps[0].label = "q<1>".to_owned();
        let svg = svg_of(&plan);
        assert!(svg.contains("cut &lt;A&gt; &amp; &quot;B&quot;"));
        assert!(svg.contains("q&lt;1&gt;: operations 1-2"));
        assert!(!svg.contains("<A>"));
        assert!(tags_balanced(&svg));
    }

    #[test]
    fn example_picture_has_legend_and_title() {
        let mut plan = three_step_plan();
        plan.outline = BoardOutline::Round { radius: 0.3 };
        plan.steps[2].grippers[1].mark = GripperMark::Press;
        let svg = svg_of(&plan);
        assert!(svg.contains("V-puncturing (3 regrasps)"));
        assert!(svg.contains("q1: operations 1-2, left+right grasp"));
        assert!(svg.contains("q2: operations 3-4, left+right grasp"));
        assert!(svg.contains("q3: operations 5-7, left grasp + right press"));
        assert!(svg.contains(">L1<") && svg.contains(">R3<"));
        assert!(svg.contains(">L2, L3<"));
        assert!(tags_balanced(&svg));
    }

    #[test]
    fn legend_compresses_operation_ranges() {
        assert_eq!(number_ranges(&[0, 1, 2, 6, 8, 9]), "1-3, 7, 9-10");
        assert_eq!(number_ranges(&[4]), "5");
    }

    #[test]
    fn plan_round_trips_through_serde() {
        let plan = three_step_plan();
        let json = serde_json::to_string(&plan).unwrap();
        assert_eq!(serde_json::from_str::<PlanPicture>(&json).unwrap(), plan);
    }
}
