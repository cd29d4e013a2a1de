//! `cargo xtask fmu`: build the cdylib for every platform (`crate::platforms`) and zip one
//! FMU per `modelDescription/*.xml`, with the license in `documentation/licenses/`.

use crate::model_description::ModelInfo;
use crate::platforms::{self, read, Platform};
use crate::workspace;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::CompressionMethod;

/// One packaged FMU.
pub struct Fmu {
    pub path: PathBuf,
    pub info: ModelInfo,
}

/// The model descriptions of the workspace, sorted by file name.
pub fn model_descriptions() -> crate::Result<Vec<PathBuf>> {
    let dir = workspace::root().join("modelDescription");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map_err(|e| format!("cannot read {}: {e}", dir.display()))?
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(format!("no model description (*.xml) in {}", dir.display()));
    }
    Ok(files)
}

/// Which binaries the archives carry.
pub enum Binaries<'a> {
    /// cross-built for these platforms (`cargo xtask fmu`, `cargo xtask test`)
    Platforms(&'a [Platform]),
    /// the host's own plain build only (`cargo xtask demo`), into `<target>/fmu-host`
    Host,
}

/// Build the binaries and package all FMUs into `<target>/fmu` (`<target>/fmu-host` for the
/// host build); returns them.
pub fn build_fmus_with(which: Binaries) -> crate::Result<Vec<Fmu>> {
    let root = workspace::root();
    let descriptions = model_descriptions()?;
    let (binaries, out_dir) = match which {
        Binaries::Platforms(platforms) => (platforms::build(platforms)?, workspace::target_dir().join("fmu")),
        Binaries::Host => (vec![platforms::build_host()?], workspace::target_dir().join("fmu-host")),
    };
    std::fs::create_dir_all(&out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let license = read(&root.join("LICENSE"))?;
    let folders: Vec<&str> = binaries.iter().map(|(p, _)| p.folder()).collect();

    let mut fmus = Vec::new();
    for xml_path in descriptions {
        let xml = read(&xml_path)?;
        let info = ModelInfo::from_path(&xml_path)?;
        let id = info.model_identifier.clone();
        if !id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(format!("{}: modelIdentifier {id:?} is not a valid C identifier", xml_path.display()));
        }
        if fmus.iter().any(|f: &Fmu| f.info.model_identifier == id) {
            return Err(format!("{}: modelIdentifier {id} is used by two model descriptions", xml_path.display()));
        }
        let model_md = std::fs::read_to_string(root.join(crate::docs::documentation_file(&id))).ok();
        if model_md.is_none() {
            eprintln!("xtask: {id}: no {} (documentation/index.html lists the variables only)", crate::docs::documentation_file(&id).display());
        }
        // Drawings, mode shapes and icon from the assembly the binary runs.
        let figures = seated_human::pictures::figures(&id).map_err(|e| format!("{id}: drawings: {e}"))?;
        let icon = seated_human::pictures::icon_png(&id).map_err(|e| e.to_string())?;
        let html = crate::docs::index_html(&info, model_md.as_deref(), &folders, &figures);
        let fmu_path = out_dir.join(format!("{id}.fmu"));
        let mut files: Vec<(String, &[u8])> = vec![
            ("modelDescription.xml".to_string(), &xml),
            // FMI 2.0 section 2.3: the optional image of the model, shown by importers.
            ("model.png".to_string(), &icon),
            ("documentation/index.html".to_string(), html.as_bytes()),
            ("documentation/licenses/LICENSE.txt".to_string(), &license),
        ];
        for (platform, bytes) in &binaries {
            files.push((format!("binaries/{}/{}", platform.folder(), platform.binary_name(&id)), bytes));
        }
        write_zip(&fmu_path, &files)?;
        let size = std::fs::metadata(&fmu_path).map(|m| m.len()).unwrap_or(0);
        eprintln!("xtask: wrote {} ({:.0} KiB)", fmu_path.display(), size as f64 / 1024.0);
        fmus.push(Fmu { path: fmu_path, info });
    }
    // The SSP's static loads come from running SeatedHuman on this machine.
    let host = platforms::Platform::host();
    if binaries.iter().any(|(p, _)| *p == host) {
        crate::ssp::write(&fmus)?;
    } else {
        eprintln!(
            "xtask: SeatedHumanInVehicle.ssp not written: its static loads come from running SeatedHuman here, and {} is not among the platforms built",
            host.folder()
        );
    }
    Ok(fmus)
}

/// Write the archive with deflate compression, plus an empty `resources/` folder
/// (FMI 2.0 allows it; importers pass its URI as fmuResourceLocation).
fn write_zip(path: &Path, files: &[(String, &[u8])]) -> crate::Result<()> {
    let tmp = path.with_extension("fmu.partial");
    let file = std::fs::File::create(&tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let err = |e: &dyn std::fmt::Display| format!("writing {}: {e}", path.display());
    let mut dirs: Vec<String> = Vec::new();
    for (name, _) in files {
        let mut prefix = String::new();
        for part in name.split('/').rev().skip(1).collect::<Vec<_>>().into_iter().rev() {
            prefix.push_str(part);
            prefix.push('/');
            if !dirs.contains(&prefix) {
                dirs.push(prefix.clone());
            }
        }
    }
    dirs.push("resources/".to_string());
    for dir in &dirs {
        zip.add_directory(dir.as_str(), options.unix_permissions(0o755)).map_err(|e| err(&e))?;
    }
    for (name, bytes) in files {
        zip.start_file(name.as_str(), options).map_err(|e| err(&e))?;
        zip.write_all(bytes).map_err(|e| err(&e))?;
    }
    zip.finish().map_err(|e| err(&e))?;
    std::fs::rename(&tmp, path).map_err(|e| err(&e))?;
    Ok(())
}
