//! Baxter's head screen (`/robot/xdisplay`, 1024x600 `bgr8`): the board seen from above with the
//! operations to apply now highlighted, and a short text (thesis 4.3: the robot tells the person
//! what to do next).
use fhrc_msgs::msg::{ModelledTask, ObjectDescription};
use fhrc_msgs::sensor_msgs::Image;
use fhrc_msgs::std_msgs::Header;
use font8x8::UnicodeFonts;
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};

/// The screen's size, pixels.
pub const WIDTH: u32 = 1024;
/// See [`WIDTH`].
pub const HEIGHT: u32 = 600;

/// The board area: a square on the left of the screen.
const BOARD_AREA: (f32, f32, f32) = (30.0, 30.0, 540.0);
/// Text column.
const TEXT_LEFT: f32 = 600.0;
/// Glyph scale of the text (8x8 glyphs).
const TEXT_SCALE: u32 = 3;
/// Characters per text line.
const LINE_CHARS: usize = 16;

/// What the screen shows at one step.
#[derive(Debug, Clone)]
pub struct Prompt<'a> {
    /// The task, when the bridge knows it.
    pub task: Option<&'a ModelledTask>,
    /// 0-based step and the number of steps.
    pub step: usize,
    /// See `step`.
    pub total_steps: usize,
    /// The operations to apply now.
    pub operations: &'a [u32],
    /// Operations applied in earlier steps.
    pub done: &'a [u32],
    /// The instruction.
    pub text: &'a str,
}

/// Draws `prompt` as a `bgr8` image for `/robot/xdisplay`.
pub fn render(prompt: &Prompt) -> Image {
    let mut pixmap = Pixmap::new(WIDTH, HEIGHT).expect("a 1024x600 pixmap");
    pixmap.fill(Color::from_rgba8(24, 28, 36, 255));
    if let Some(task) = prompt.task {
        draw_board(&mut pixmap, task, prompt);
    }
    draw_text(&mut pixmap, prompt);
    to_bgr8(&pixmap)
}

/// Maps object-frame x, y (m) to screen pixels, the board filling the board area.
struct BoardView {
    scale: f32,
    centre: (f32, f32),
}

impl BoardView {
    fn new(object: &ObjectDescription) -> Self {
        let half = half_extent(object).max(1e-3) as f32;
        let (left, top, size) = BOARD_AREA;
        Self {
            scale: 0.45 * size / half,
            centre: (left + 0.5 * size, top + 0.5 * size),
        }
    }

    fn point(&self, x: f64, y: f64) -> (f32, f32) {
        (
            self.centre.0 + self.scale * x as f32,
            self.centre.1 - self.scale * y as f32,
        )
    }
}

/// The largest half-extent of the object's top view, m.
fn half_extent(object: &ObjectDescription) -> f64 {
    match object.shape {
        ObjectDescription::SHAPE_BOX => object
            .dimensions
            .iter()
            .take(2)
            .map(|d| 0.5 * d)
            .fold(0.0, f64::max),
        ObjectDescription::SHAPE_CYLINDER => object.dimensions.first().copied().unwrap_or(0.0),
        _ => object
            .vertices
            .iter()
            .map(|v| v.x.abs().max(v.y.abs()))
            .fold(0.0, f64::max),
    }
    .max(0.0)
}

fn draw_board(pixmap: &mut Pixmap, task: &ModelledTask, prompt: &Prompt) {
    let view = BoardView::new(&task.object);
    if let Some(outline) = board_outline(&task.object, &view) {
        pixmap.fill_path(
            &outline,
            &paint(196, 160, 112),
            FillRule::Winding,
            Transform::identity(),
            None,
        );
    }
    for modelled in &task.operations {
        let p = &modelled.operation.pose.position;
        let (x, y) = view.point(p.x, p.y);
        let (color, radius) = if prompt.operations.contains(&modelled.index) {
            (paint(220, 30, 30), 11.0)
        } else if prompt.done.contains(&modelled.index) {
            (paint(40, 150, 60), 6.0)
        } else {
            (paint(90, 90, 90), 6.0)
        };
        if let Some(dot) = PathBuilder::from_circle(x, y, radius) {
            pixmap.fill_path(&dot, &color, FillRule::Winding, Transform::identity(), None);
        }
    }
}

fn board_outline(object: &ObjectDescription, view: &BoardView) -> Option<tiny_skia::Path> {
    match object.shape {
        ObjectDescription::SHAPE_BOX if object.dimensions.len() >= 2 => {
            let (x0, y0) = view.point(-0.5 * object.dimensions[0], 0.5 * object.dimensions[1]);
            let (x1, y1) = view.point(0.5 * object.dimensions[0], -0.5 * object.dimensions[1]);
            Rect::from_ltrb(x0, y0, x1, y1).map(PathBuilder::from_rect)
        }
        ObjectDescription::SHAPE_CYLINDER if !object.dimensions.is_empty() => {
            let (x, y) = view.point(0.0, 0.0);
            PathBuilder::from_circle(x, y, view.scale * object.dimensions[0] as f32)
        }
        _ => {
            let mut builder = PathBuilder::new();
            for (i, v) in object.vertices.iter().enumerate() {
                let (x, y) = view.point(v.x, v.y);
                if i == 0 {
                    builder.move_to(x, y);
                } else {
                    builder.line_to(x, y);
                }
            }
            builder.close();
            builder.finish()
        }
    }
}

fn draw_text(pixmap: &mut Pixmap, prompt: &Prompt) {
    let mut y = 40;
    let title = format!("Step {} of {}", prompt.step + 1, prompt.total_steps);
    y = draw_line(pixmap, &title, y, [255, 255, 255]) + 16;
    for line in wrap(prompt.text, LINE_CHARS) {
        y = draw_line(pixmap, &line, y, [230, 230, 160]);
        if y > HEIGHT as i32 - 80 {
            break;
        }
    }
    let hint = if prompt.step + 1 < prompt.total_steps {
        "Then press Regrasp"
    } else {
        "Then press Next"
    };
    draw_line(pixmap, hint, HEIGHT as i32 - 60, [140, 200, 255]);
    let frame = Rect::from_xywh(BOARD_AREA.0, BOARD_AREA.1, BOARD_AREA.2, BOARD_AREA.2);
    if let Some(frame) = frame {
        pixmap.stroke_path(
            &PathBuilder::from_rect(frame),
            &paint(70, 80, 95),
            &Stroke::default(),
            Transform::identity(),
            None,
        );
    }
}

/// Draws one line of text at `y` and returns the next line's `y`.
fn draw_line(pixmap: &mut Pixmap, text: &str, y: i32, rgb: [u8; 3]) -> i32 {
    let glyph = 8 * TEXT_SCALE as i32;
    for (i, c) in text.chars().enumerate() {
        let bitmap = font8x8::BASIC_FONTS
            .get(c)
            .or_else(|| font8x8::BASIC_FONTS.get('?'))
            .unwrap_or([0; 8]);
        let x = TEXT_LEFT as i32 + i as i32 * glyph;
        draw_glyph(pixmap, &bitmap, x, y, rgb);
    }
    y + glyph + 8
}

fn draw_glyph(pixmap: &mut Pixmap, bitmap: &[u8; 8], x: i32, y: i32, rgb: [u8; 3]) {
    let width = pixmap.width() as i32;
    let height = pixmap.height() as i32;
    let scale = TEXT_SCALE as i32;
    let data = pixmap.data_mut();
    for (row, bits) in bitmap.iter().enumerate() {
        for col in 0..8 {
            if bits & (1 << col) == 0 {
                continue;
            }
            for dy in 0..scale {
                for dx in 0..scale {
                    let px = x + col * scale + dx;
                    let py = y + row as i32 * scale + dy;
                    if (0..width).contains(&px) && (0..height).contains(&py) {
                        let at = 4 * (py * width + px) as usize;
                        data[at..at + 4].copy_from_slice(&[rgb[0], rgb[1], rgb[2], 255]);
                    }
                }
            }
        }
    }
}

/// Splits `text` into lines of at most `width` characters at spaces.
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let mut word: String = word.chars().take(width).collect();
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(&std::mem::take(&mut word));
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

fn paint(r: u8, g: u8, b: u8) -> Paint<'static> {
    let mut paint = Paint::default();
    paint.set_color_rgba8(r, g, b, 255);
    paint.anti_alias = true;
    paint
}

fn to_bgr8(pixmap: &Pixmap) -> Image {
    let data = pixmap
        .pixels()
        .iter()
        .flat_map(|p| {
            let c = p.demultiply();
            [c.blue(), c.green(), c.red()]
        })
        .collect();
    Image {
        header: Header::now("xdisplay"),
        height: HEIGHT,
        width: WIDTH,
        encoding: "bgr8".into(),
        is_bigendian: 0,
        step: 3 * WIDTH,
        data,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fhrc_msgs::geometry_msgs::Pose;
    use fhrc_msgs::msg::{ForcefulOperation, ModelledOperation};

    fn pixel(image: &Image, x: u32, y: u32) -> [u8; 3] {
        let at = (y * image.step + 3 * x) as usize;
        [image.data[at], image.data[at + 1], image.data[at + 2]]
    }

    fn task() -> ModelledTask {
        let operation = |index: u32, x: f64| ModelledOperation {
            index,
            operation: ForcefulOperation {
                pose: Pose {
                    position: fhrc_msgs::geometry_msgs::Point { x, y: 0.0, z: 0.01 },
                    ..Pose::default()
                },
                ..ForcefulOperation::default()
            },
            ..ModelledOperation::default()
        };
        ModelledTask {
            object: ObjectDescription {
                shape: ObjectDescription::SHAPE_BOX,
                dimensions: vec![0.6, 0.4, 0.02],
                ..ObjectDescription::default()
            },
            operations: vec![operation(0, -0.2), operation(1, 0.2)],
            ..ModelledTask::default()
        }
    }

    #[test]
    fn the_screen_is_baxters_size_and_highlights_the_operations_to_apply() {
        let task = task();
        let image = render(&Prompt {
            task: Some(&task),
            step: 0,
            total_steps: 2,
            operations: &[1],
            done: &[],
            text: "Cut along the line",
        });
        assert_eq!(
            (image.width, image.height, image.encoding.as_str()),
            (1024, 600, "bgr8")
        );
        assert_eq!(image.data.len(), 1024 * 600 * 3);
        let view = BoardView::new(&task.object);
        let (x1, y1) = view.point(0.2, 0.0);
        let (x0, y0) = view.point(-0.2, 0.0);
        assert_eq!(
            pixel(&image, x1 as u32, y1 as u32),
            [30, 30, 220],
            "highlighted in red"
        );
        assert_eq!(
            pixel(&image, x0 as u32, y0 as u32),
            [90, 90, 90],
            "others grey"
        );
        let (bx, by) = view.point(0.0, 0.15);
        assert_eq!(
            pixel(&image, bx as u32, by as u32),
            [112, 160, 196],
            "the board"
        );
    }

    #[test]
    fn text_wraps_at_spaces_and_cuts_long_words() {
        assert_eq!(
            wrap("Drill holes 1-4 then press Regrasp", 16),
            ["Drill holes 1-4", "then press", "Regrasp"]
        );
        assert_eq!(wrap("abcdefghijklmnopqrstuvwxyz", 16), ["abcdefghijklmnop"]);
        assert!(wrap("", 16).is_empty());
    }
}
