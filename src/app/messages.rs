//! The one channel from the app to the user: a short log of messages with a severity. The
//! status bar shows the latest; an error (something the user asked for failed) also waits in
//! a dialog until dismissed, so it is not missed. Bounded, so a message every frame cannot
//! grow it.

use std::collections::VecDeque;

/// Messages kept for the status bar's history.
pub const MAX_MESSAGES: usize = 32;

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// Something the user did worked ("saved scene.ron").
    Info,
    /// Something went wrong and the app went on: a shader that failed to compile (the last good
    /// one keeps drawing), a GPU error, an autosave that could not be written.
    Warning,
    /// Something the user asked for did not happen (a file would not open or save). Shown in
    /// a dialog as well, until dismissed.
    Error,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Message {
    pub severity: Severity,
    pub text: String,
}

#[derive(Clone, Debug, Default)]
pub struct Messages {
    /// Oldest first.
    log: VecDeque<Message>,
    /// The latest error, until the user dismisses it.
    unseen_error: Option<Message>,
}

impl Messages {
    pub fn push(&mut self, severity: Severity, text: impl Into<String>) {
        let message = Message {
            severity,
            text: text.into(),
        };
        if severity == Severity::Error {
            self.unseen_error = Some(message.clone());
        }
        self.log.push_back(message);
        while self.log.len() > MAX_MESSAGES {
            self.log.pop_front();
        }
    }

    pub fn info(&mut self, text: impl Into<String>) {
        self.push(Severity::Info, text);
    }

    pub fn warn(&mut self, text: impl Into<String>) {
        self.push(Severity::Warning, text);
    }

    pub fn error(&mut self, text: impl Into<String>) {
        self.push(Severity::Error, text);
    }

    /// What the status bar shows.
    pub fn latest(&self) -> Option<&Message> {
        self.log.back()
    }

    /// Every kept message, oldest first.
    pub fn iter(&self) -> impl DoubleEndedIterator<Item = &Message> {
        self.log.iter()
    }

    /// The error the dialog shows, until [`Messages::dismiss_error`].
    pub fn unseen_error(&self) -> Option<&Message> {
        self.unseen_error.as_ref()
    }

    pub fn dismiss_error(&mut self) {
        self.unseen_error = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_latest_message_is_shown_and_the_log_is_bounded() {
        let mut messages = Messages::default();
        assert!(messages.latest().is_none());
        for i in 0..MAX_MESSAGES + 10 {
            messages.info(format!("saved {i}"));
        }
        assert_eq!(messages.iter().count(), MAX_MESSAGES);
        assert_eq!(
            messages.latest().map(|m| m.text.as_str()),
            Some(format!("saved {}", MAX_MESSAGES + 9).as_str())
        );
        assert_eq!(
            messages.iter().next().map(|m| m.text.as_str()),
            Some("saved 10"),
            "the oldest went first"
        );
    }

    #[test]
    fn an_error_waits_for_the_user_and_a_warning_does_not() {
        let mut messages = Messages::default();
        messages.warn("phong.wgsl:5:3: expected ')'");
        assert!(messages.unseen_error().is_none());
        messages.error("cannot open broken.ron");
        // A later message takes the status bar; the error still waits in its dialog.
        messages.info("saved scene.ron");
        assert_eq!(messages.latest().map(|m| m.severity), Some(Severity::Info));
        assert_eq!(
            messages.unseen_error().map(|m| m.text.as_str()),
            Some("cannot open broken.ron")
        );
        messages.dismiss_error();
        assert!(messages.unseen_error().is_none());
        assert_eq!(messages.iter().count(), 3, "dismissing keeps the log");
    }
}
