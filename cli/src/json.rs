//! A minimal JSON object writer: numbers and strings, all the CLI needs.

use std::fmt::Write;

/// Builds `{"key":value,...}` on one line, keys in insertion order.
pub struct Object {
    text: String,
}

impl Object {
    pub fn new() -> Self {
        Object {
            text: String::from("{"),
        }
    }

    fn key(&mut self, key: &str) {
        debug_assert!(key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'));
        if self.text.len() > 1 {
            self.text.push(',');
        }
        let _ = write!(self.text, "\"{key}\":");
    }

    pub fn int(mut self, key: &str, value: u64) -> Self {
        self.key(key);
        let _ = write!(self.text, "{value}");
        self
    }

    /// Non-finite values (not representable in JSON) become `null`.
    pub fn float(mut self, key: &str, value: f64) -> Self {
        self.key(key);
        if value.is_finite() {
            // Display never uses exponent notation and always prints a valid JSON number.
            let _ = write!(self.text, "{value}");
        } else {
            self.text.push_str("null");
        }
        self
    }

    /// A string value, escaped as JSON requires (quote, backslash, control characters).
    pub fn string(mut self, key: &str, value: &str) -> Self {
        self.key(key);
        self.text.push('"');
        for c in value.chars() {
            match c {
                '"' => self.text.push_str("\\\""),
                '\\' => self.text.push_str("\\\\"),
                c if (c as u32) < 0x20 => {
                    let _ = write!(self.text, "\\u{:04x}", c as u32);
                }
                c => self.text.push(c),
            }
        }
        self.text.push('"');
        self
    }

    pub fn finish(mut self) -> String {
        self.text.push('}');
        self.text
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn writes_one_line() {
        let s = super::Object::new()
            .int("a", 3)
            .float("b", 0.25)
            .float("c", f64::NAN)
            .string("d", "x \"y\" \\ \n")
            .finish();
        assert_eq!(s, r#"{"a":3,"b":0.25,"c":null,"d":"x \"y\" \\ \u000a"}"#);
        assert_eq!(super::Object::new().finish(), "{}");
    }
}
