//! Options a command reads before the options every run shares (`args::parse_run`): `evd
//! contacts` and `evd picture` take theirs out of the argument list and pass on the rest.

use std::ffi::OsString;

use crate::Failure;

/// One `--key` or `--key=value` argument offered to a command.
pub struct OwnOption<'a> {
    pub key: &'a str,
    inline: Option<&'a str>,
    following: &'a mut std::vec::IntoIter<OsString>,
}

impl OwnOption<'_> {
    /// The option's value: after `=`, else the next argument.
    pub fn value(&mut self) -> Result<String, Failure> {
        match self.inline {
            Some(v) => Ok(v.to_owned()),
            None => self
                .following
                .next()
                .and_then(|v| v.to_str().map(str::to_owned))
                .ok_or_else(|| Failure::Usage(format!("{} needs a value", self.key))),
        }
    }

    /// Checks that a flag was not given a value.
    pub fn flag(&self) -> Result<(), Failure> {
        match self.inline {
            Some(_) => Err(Failure::Usage(format!("{} takes no value", self.key))),
            None => Ok(()),
        }
    }
}

/// Offers every argument before `--` to `take`, which says whether it was the command's own
/// (reading its value if it has one); returns the others, in order, and everything from `--`.
pub fn split(
    args: Vec<OsString>,
    mut take: impl FnMut(&mut OwnOption) -> Result<bool, Failure>,
) -> Result<Vec<OsString>, Failure> {
    let mut rest = Vec::new();
    let mut it = args.into_iter();
    while let Some(arg) = it.next() {
        let Some(text) = arg.to_str().map(str::to_owned) else {
            rest.push(arg);
            continue;
        };
        if text == "--" {
            rest.push(arg);
            rest.extend(it.by_ref());
            break;
        }
        let (key, inline) = match text.split_once('=') {
            Some((k, v)) if k.starts_with("--") => (k, Some(v)),
            _ => (text.as_str(), None),
        };
        let mut option = OwnOption { key, inline, following: &mut it };
        if !take(&mut option)? {
            rest.push(arg);
        }
    }
    Ok(rest)
}
