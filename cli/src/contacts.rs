//! `evd contacts`: contact areas between atoms (faces within the probe distance), and with
//! `--atoms` per-atom SAS areas and SAS-clipped region volumes (`evd::contacts`).

use std::ffi::OsString;
use std::io::Write;
use std::time::Instant;

use evd::contacts::{self, ContactOptions};

use crate::args::{parse_count, parse_run, Kind, RunArgs};
use crate::input::Input;
use crate::json::Object;
use crate::Failure;

#[derive(Clone, Debug, PartialEq)]
pub struct ContactArgs {
    pub run: RunArgs,
    pub options: ContactOptions,
    pub atoms: bool,
    pub json: bool,
    pub timing: bool,
}

/// Splits off the contact options, the rest is parsed like any other run.
pub fn parse(args: Vec<OsString>) -> Result<ContactArgs, Failure> {
    let mut options = ContactOptions::default();
    let (mut atoms, mut json, mut timing) = (false, false, false);
    let rest = crate::own_options::split(args, |o| {
        match o.key {
            "--probe" => options.probe = number(&o.value()?, "--probe", true)?,
            "--max-edge-length" => options.max_edge_length = number(&o.value()?, "--max-edge-length", false)?,
            "--sas-points" => options.sas_points = parse_count(&o.value()?, "--sas-points")?,
            "--atoms" => atoms = o.flag().map(|()| true)?,
            "--json" => json = o.flag().map(|()| true)?,
            "--timing" => timing = o.flag().map(|()| true)?,
            _ => return Ok(false),
        }
        Ok(true)
    })?;
    let run = parse_run(rest, Kind::Contacts)?;
    Ok(ContactArgs { run, options, atoms, json, timing })
}

fn number(text: &str, what: &str, zero_ok: bool) -> Result<f64, Failure> {
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() && (v > 0.0 || (zero_ok && v == 0.0)) => Ok(v),
        _ => Err(Failure::Usage(format!(
            "{what} `{text}`: expected a finite number {}",
            if zero_ok { ">= 0" } else { "> 0" }
        ))),
    }
}

/// Identity fields of ball `i` as contact rows show them: serial chain resname resnum icode
/// atom (`.` when empty or for a ball file).
fn identity(input: &Input, i: usize) -> [String; 6] {
    let [serial, chain, resname, resnum, icode, atom, _element] = input.identity(i);
    [serial, chain, resname, resnum, icode, atom]
}

const ID: [&str; 6] = ["serial", "chain", "resname", "resnum", "icode", "atom"];

pub fn run(c: &ContactArgs) -> Result<(), Failure> {
    let t0 = Instant::now();
    let input = crate::input::read(&c.run.source, &c.run.structure)?;
    let t_read = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let d = crate::progress::build(&input.balls, &c.run.options, c.run.progress)
        .map_err(|e| Failure::Build(format!("{}: build failed: {e}", input.name)))?;
    let t_build = t1.elapsed().as_secs_f64();
    let t2 = Instant::now();
    let set = contacts::contacts(&d, &c.options);
    let t_contacts = t2.elapsed().as_secs_f64();
    let mut t_atoms = 0.0;
    let measures = if c.atoms {
        let t3 = Instant::now();
        let m = contacts::atom_measures(&d, &set, &c.options);
        t_atoms = t3.elapsed().as_secs_f64();
        Some(m)
    } else {
        None
    };
    if set.anomalies > 0 {
        eprintln!("evd: warning: {} faces with an inconsistent SAS boundary", set.anomalies);
    }
    if c.timing {
        eprint!("evd contacts: {} balls, read {t_read:.3} s, build {t_build:.3} s, contacts {t_contacts:.3} s", input.balls.len());
        if c.atoms {
            eprint!(", SAS areas and volumes {t_atoms:.3} s");
        }
        eprintln!(" ({} contacts)", set.contacts.len());
    }
    let o = &c.options;
    crate::emit(|out: &mut dyn Write| {
        if !c.json {
            writeln!(
                out,
                "# evd contacts: {}; probe {}; max edge length {}{}",
                input.name,
                o.probe,
                o.max_edge_length,
                if c.atoms { format!("; SAS points {}", o.sas_points) } else { String::new() }
            )?;
        }
        match &measures {
            None => {
                if !c.json {
                    let mut cols = vec!["i".to_owned(), "j".to_owned()];
                    for side in ["i", "j"] {
                        cols.extend(ID.iter().map(|k| format!("{k}_{side}")));
                    }
                    cols.push("area".into());
                    writeln!(out, "{}", cols.join("\t"))?;
                }
                for ct in &set.contacts {
                    let [i, j] = ct.balls.map(|b| b as usize);
                    let (a, b) = (identity(&input, i), identity(&input, j));
                    if c.json {
                        let mut obj = Object::new().int("i", i as u64).int("j", j as u64);
                        for (side, id) in [("i", &a), ("j", &b)] {
                            obj = id_json(obj, id, side);
                        }
                        writeln!(out, "{}", obj.float("area", ct.area).finish())?;
                    } else {
                        writeln!(out, "{i}\t{j}\t{}\t{}\t{:.6}", a.join("\t"), b.join("\t"), ct.area)?;
                    }
                }
            }
            Some(m) => {
                if !c.json {
                    writeln!(out, "index\t{}\tr\tsas_area\tvolume\tcontact_area", ID.join("\t"))?;
                }
                for (i, a) in m.iter().enumerate() {
                    let id = identity(&input, i);
                    let r = input.balls[i].radius;
                    if c.json {
                        let obj = id_json(Object::new().int("index", i as u64), &id, "");
                        let obj = obj.float("r", r).float("sas_area", a.sas_area).float("volume", a.volume);
                        writeln!(out, "{}", obj.float("contact_area", a.contact_area).finish())?;
                    } else {
                        writeln!(
                            out,
                            "{i}\t{}\t{r}\t{:.6}\t{:.6}\t{:.6}",
                            id.join("\t"),
                            a.sas_area,
                            a.volume,
                            a.contact_area
                        )?;
                    }
                }
            }
        }
        Ok(())
    })
}

fn id_json(mut obj: Object, id: &[String; 6], side: &str) -> Object {
    for (k, v) in ID.iter().zip(id) {
        let key = if side.is_empty() { (*k).to_owned() } else { format!("{k}_{side}") };
        obj = obj.string(&key, v);
    }
    obj
}
