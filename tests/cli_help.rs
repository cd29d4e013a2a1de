//! Every command of `seated-human` documents itself: `--help` of each (sub)command exits 0,
//! and every option and positional argument has a help text.

use clap::CommandFactory;
use seated_human::cli::Cli;
use std::process::Command;

/// The command paths (e.g. ["semi-supine", "tornado"]) of every command, the top level first.
fn command_paths(command: &clap::Command, prefix: Vec<String>, out: &mut Vec<(Vec<String>, clap::Command)>) {
    out.push((prefix.clone(), command.clone()));
    for sub in command.get_subcommands().filter(|s| s.get_name() != "help") {
        let mut path = prefix.clone();
        path.push(sub.get_name().to_string());
        command_paths(sub, path, out);
    }
}

#[test]
fn every_command_has_help_and_every_option_a_help_text() {
    let mut commands = Vec::new();
    let mut root = Cli::command();
    root.build();
    command_paths(&root, Vec::new(), &mut commands);
    assert!(commands.len() >= 12, "{} commands", commands.len());
    let mut missing = Vec::new();
    for (path, command) in &commands {
        for arg in command.get_arguments() {
            let id = arg.get_id().as_str();
            if id == "help" || id == "version" {
                continue;
            }
            let text = arg.get_help().map(|h| h.to_string()).unwrap_or_default();
            if text.trim().is_empty() {
                missing.push(format!("seated-human {} --{id}", path.join(" ")));
            }
        }
        let mut args: Vec<&str> = path.iter().map(String::as_str).collect();
        args.push("--help");
        let out = Command::new(env!("CARGO_BIN_EXE_seated-human")).args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(0), "seated-human {}: {}", args.join(" "), String::from_utf8_lossy(&out.stderr));
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.contains("Usage:"), "seated-human {}: {text}", args.join(" "));
    }
    assert!(missing.is_empty(), "options without a help text:\n{}", missing.join("\n"));
}
