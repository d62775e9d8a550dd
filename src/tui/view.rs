//! How the world pane looks at the world: zoom, the centre it is panned to,
//! whether it follows the robot, whether vertices carry their labels, and
//! which vertex is being inspected. Plain state; the pane reads it.

/// Zoom levels beyond the fitted picture.
pub const MAX_ZOOM: u8 = 6;

#[derive(Clone, Debug, PartialEq)]
pub struct WorldView {
    /// 0 shows the whole world; each level closer.
    pub zoom: u8,
    /// The world point at the pane's centre when zoomed (none: the robot).
    pub centre: Option<(f64, f64)>,
    /// Keep the robot at the centre while zoomed.
    pub follow: bool,
    /// Map numbers beside the vertices of S.
    pub labels: bool,
    /// Zoomed out all the way on a grid world too large for the pane: the
    /// whole world on the canvas instead of the grid around the robot.
    pub overview: bool,
}

impl Default for WorldView {
    fn default() -> Self {
        WorldView {
            zoom: 0,
            centre: None,
            follow: true,
            labels: true,
            overview: false,
        }
    }
}

impl WorldView {
    /// Zooms in one level; the first level centres on `at` (where the robot is,
    /// or where the mouse points).
    pub fn zoom_in(&mut self, at: Option<(f64, f64)>) {
        if self.zoom == 0 || at.is_some() && !self.follow {
            self.centre = at.or(self.centre);
        }
        self.zoom = (self.zoom + 1).min(MAX_ZOOM);
    }

    pub fn zoom_out(&mut self) {
        self.zoom = self.zoom.saturating_sub(1);
        if self.zoom == 0 {
            self.centre = None;
        }
    }

    /// Moves the centre by `d` world units; panning stops following.
    pub fn pan(&mut self, from: (f64, f64), d: (f64, f64)) {
        self.follow = false;
        self.centre = Some((from.0 + d.0, from.1 + d.1));
    }
}
