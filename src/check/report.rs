//! The list of violations a check collects, capped at [`MAX_MESSAGES`], and the [`fail!`]
//! macro every stage reports through.
//!
//! Past the cap, messages are only counted, so a badly broken diagram costs no more than a
//! nearly valid one to report.

use super::MAX_MESSAGES;
use crate::diagram::NONE;

pub(super) struct Report {
    pub(super) msgs: Vec<String>,
    pub(super) more: usize,
}

impl Report {
    pub(super) fn room(&self) -> bool {
        self.msgs.len() < MAX_MESSAGES
    }
    pub(super) fn any(&self) -> bool {
        !self.msgs.is_empty() || self.more > 0
    }
    pub(super) fn finish(self) -> Vec<String> {
        let mut v = self.msgs;
        if self.more > 0 {
            v.push(format!("... and {} more violation(s)", self.more));
        }
        v
    }
}

/// Records one violation in a [`Report`] (`fail!(r, "format", args...)`).
macro_rules! fail {
    ($r:expr, $($arg:tt)*) => {
        if $r.room() { $r.msgs.push(format!($($arg)*)); } else { $r.more += 1; }
    };
}
pub(super) use fail;

/// A vertex or ball index for a message: `none` for [`NONE`].
pub(super) fn idx(i: u32) -> String {
    if i == NONE {
        "none".to_string()
    } else {
        i.to_string()
    }
}

#[cfg(test)]
mod tests {
    use crate::check::fixtures::tetra;
    use crate::check::{check, MAX_MESSAGES};

    #[test]
    fn messages_are_capped() {
        let mut d = tetra();
        for v in 0..200 {
            let mut x = d.vertices[0];
            x.center = [v as f64, 0.0, 0.0];
            d.vertices.push(x);
            d.vertex_spheres.push(0);
        }
        let msgs = check(&d).unwrap_err();
        assert!(msgs.len() <= MAX_MESSAGES + 1, "{} messages", msgs.len());
        assert!(msgs.last().unwrap().contains("more violation"));
    }
}
