//! The model-description checks of build.rs, fed deliberately broken descriptions: each
//! class of mistake must be caught with a message that says what to fix.

#[allow(dead_code)]
#[path = "../build.rs"]
mod build_script;

use build_script::{check_model_description, check_output_table, constant_name, output_tables, snake_case, variable_list_guid};

const GOOD: &str = include_str!("models/MassSpring.xml");
const SEATED_HUMAN: &str = include_str!("../modelDescription/SeatedHuman.xml");

/// `GOOD` with one text replaced (which must occur), then the GUID made current so that
/// only the intended mistake is reported.
fn broken(from: &str, to: &str) -> String {
    assert!(GOOD.contains(from), "{from:?} not in the test description");
    with_current_guid(&GOOD.replacen(from, to, 1))
}

fn with_current_guid(xml: &str) -> String {
    match check_model_description(xml, "MassSpring") {
        Err(errors) => {
            let stale = errors.iter().find_map(|e| e.split("Put guid=\"").nth(1).map(|r| r[..38].to_string()));
            match stale {
                Some(guid) => {
                    let start = xml.find("guid=\"").unwrap() + 6;
                    format!("{}{}{}", &xml[..start], guid, &xml[start + 38..])
                }
                None => xml.to_string(),
            }
        }
        Ok(_) => xml.to_string(),
    }
}

fn errors_of(xml: &str) -> Vec<String> {
    check_model_description(xml, "MassSpring").expect_err("the broken description was accepted")
}

fn assert_caught(xml: &str, expected: &str) {
    let errors = errors_of(xml);
    assert!(errors.iter().any(|e| e.contains(expected)), "expected {expected:?} in {errors:#?}");
}

#[test]
fn the_shipped_descriptions_pass() {
    let seated = check_model_description(SEATED_HUMAN, "SeatedHuman").unwrap();
    assert_eq!(seated.variables.len(), 84);
    assert_eq!(seated.outputs.len(), 14);
    let pelvis_az = seated.outputs.iter().find(|(vr, _)| *vr == 312).unwrap();
    assert_eq!(pelvis_az.1.as_deref(), Some(&[200, 201, 202, 203][..]));
    let l5s1 = seated.outputs.iter().find(|(vr, _)| *vr == 304).unwrap();
    assert_eq!(l5s1.1.as_deref(), Some(&[][..]), "disc forces depend on states only");
    check_model_description(GOOD, "MassSpring").unwrap();
}

#[test]
fn duplicate_names_and_value_references() {
    assert_caught(&broken("name=\"damping\"", "name=\"stiffness\""), "duplicate name");
    assert_caught(&broken("valueReference=\"3\"", "valueReference=\"2\""), "duplicate valueReference 2");
}

#[test]
fn illegal_causality_variability_initial_combinations() {
    assert_caught(
        &broken("name=\"force\" valueReference=\"200\" causality=\"input\" variability=\"continuous\"", "name=\"force\" valueReference=\"200\" causality=\"input\" variability=\"fixed\""),
        "causality Input with variability Fixed is not allowed",
    );
    assert_caught(
        &broken("causality=\"parameter\" variability=\"fixed\" description=\"Mass\"", "causality=\"parameter\" variability=\"continuous\" description=\"Mass\""),
        "causality Parameter with variability Continuous is not allowed",
    );
    assert_caught(
        &broken("causality=\"parameter\" variability=\"fixed\" description=\"Mass\"", "causality=\"parameter\" variability=\"fixed\" initial=\"calculated\" description=\"Mass\""),
        "initial Calculated is not allowed",
    );
    assert_caught(
        &broken("variability=\"tunable\" description=\"Extrapolate", "variability=\"continuous\" description=\"Extrapolate"),
        "not allowed",
    );
}

#[test]
fn start_values_required_and_forbidden() {
    assert_caught(&broken("<Real unit=\"kg\" start=\"1\" min=\"0.001\"/>", "<Real unit=\"kg\" min=\"0.001\"/>"), "start value required");
    assert_caught(&broken("<Real unit=\"N\" start=\"0\"/>", "<Real unit=\"N\"/>"), "start value required");
    assert_caught(&broken("<Real unit=\"Hz\"/>", "<Real unit=\"Hz\" start=\"1\"/>"), "start value not allowed");
    assert_caught(&broken("start=\"100\" min=\"0\"", "start=\"-100\" min=\"0\""), "outside");
    assert_caught(&broken("declaredType=\"Fault\" start=\"0\"", "declaredType=\"Fault\" start=\"9\""), "outside");
}

#[test]
fn undeclared_units_and_types() {
    assert_caught(&broken("<Real unit=\"Hz\"/>", "<Real unit=\"rpm\"/>"), "unit \"rpm\" is not declared");
    assert_caught(&broken("declaredType=\"Fault\"", "declaredType=\"Failure\""), "declaredType \"Failure\" is not declared");
}

#[test]
fn model_structure_indices() {
    assert_caught(&broken("<Unknown index=\"12\" dependencies=\"9\"/>", "<Unknown index=\"13\" dependencies=\"9\"/>"), "out of range");
    assert_caught(&broken("<Unknown index=\"12\" dependencies=\"9\"/>", "<Unknown index=\"12\" dependencies=\"2\"/>"), "must be an input");
    assert_caught(&broken("<Unknown index=\"12\" dependencies=\"9\"/>", "<Unknown index=\"9\" dependencies=\"\"/>"), "must point at an output");
    assert_caught(
        &broken("<Unknown index=\"12\" dependencies=\"9\"/>\n    </Outputs>", "</Outputs>"),
        "must list every causality=\"output\" variable",
    );
    assert_caught(&broken("<Unknown index=\"8\"/>", ""), "InitialUnknowns must list");
}

#[test]
fn model_identifier_must_match_the_file_stem() {
    let errors = check_model_description(GOOD, "SpringMass").unwrap_err();
    assert!(errors.iter().any(|e| e.contains("differs from the file name \"SpringMass\"")), "{errors:#?}");
}

#[test]
fn a_stale_guid_is_caught_and_the_right_one_printed() {
    let stale = GOOD.replacen("name=\"damping\"", "name=\"damper\"", 1);
    let errors = errors_of(&stale);
    let checked_guid = {
        let fixed = with_current_guid(&stale);
        check_model_description(&fixed, "MassSpring").unwrap().guid
    };
    assert!(
        errors.iter().any(|e| e.contains("is stale") && e.contains(&format!("Put guid=\"{checked_guid}\""))),
        "{errors:#?}"
    );
}

#[test]
fn guid_depends_on_the_variable_list_only() {
    let description = check_model_description(GOOD, "MassSpring").unwrap();
    let guid = variable_list_guid("MassSpring", &description.variables);
    assert_eq!(guid, description.guid);
    assert!(guid.starts_with('{') && guid.ends_with('}') && guid.len() == 38);
    // Descriptions and start values may change without a new GUID.
    let retouched = GOOD.replacen("description=\"Mass\"", "description=\"Moving mass\"", 1).replacen("start=\"100\"", "start=\"120\"", 1);
    assert_eq!(check_model_description(&retouched, "MassSpring").unwrap().guid, guid);
}

#[test]
fn generated_names() {
    assert_eq!(snake_case("SeatedHuman"), "seated_human");
    assert_eq!(snake_case("MassSpring"), "mass_spring");
    assert_eq!(snake_case("FMUModel2"), "fmu_model2");
    assert_eq!(constant_name("L5S1_Fc"), "L5S1_FC");
    assert_eq!(constant_name("mode1_f"), "MODE1_F");
    assert_eq!(constant_name("a.b[1]"), "A_B_1_");
}

#[test]
fn the_generated_tables_match_the_contract() {
    use seated_human::cosim::generated::seated_human::{types, vr, DESCRIPTION, GUID, MODEL_IDENTIFIER};
    assert_eq!(MODEL_IDENTIFIER, "SeatedHuman");
    assert_eq!(DESCRIPTION.guid, GUID);
    assert_eq!((vr::BODY_HEIGHT.get(), vr::POSTURE.get(), vr::FEET_ON_SEAT.get()), (1, 3, 4));
    assert_eq!((vr::SEAT_AZ.get(), vr::L5S1_FC.get(), vr::TORSO_AZ.get(), vr::MODE8_F.get()), (201, 304, 313, 118));
    assert_eq!(types::POSTURE.item(2).unwrap().name, "bent_forward");
    let height = DESCRIPTION.variable(vr::BODY_HEIGHT).unwrap();
    assert_eq!((height.min, height.max, height.unit), (Some(1.4), Some(2.1), Some("m")));
    for v in DESCRIPTION.variables {
        assert_eq!(DESCRIPTION.variable(v.value_reference).unwrap().name, v.name);
    }
    assert!(DESCRIPTION.has_log_category("logCalls"));
    assert_eq!(DESCRIPTION.default_experiment.step_size, Some(0.001));
}

/// The shipped SeatedHuman description lists the output table's rows in order; a table in
/// another order, with another unit or another length is refused, naming row and entries.
#[test]
fn output_table_must_match_the_output_variables() {
    let seated = check_model_description(SEATED_HUMAN, "SeatedHuman").unwrap();
    let (_, source, table) = output_tables().into_iter().find(|(id, _, _)| *id == "SeatedHuman").unwrap();
    check_output_table(&seated, source, &table).unwrap();

    let mut swapped = table.clone();
    swapped.swap(6, 7);
    let errors = check_output_table(&seated, source, &swapped).unwrap_err();
    assert_eq!(errors.len(), 2, "{errors:#?}");
    assert!(errors[0].contains("output 6: the XML has \"seat_Fx\" [N] but the output table in src/models/seated_human/outputs.rs has \"seat_Fz\" [N]"), "{errors:#?}");

    let mut wrong_unit = table.clone();
    wrong_unit[10].1 = "N";
    let errors = check_output_table(&seated, source, &wrong_unit).unwrap_err();
    assert!(errors[0].contains("\"head_ax\" [m/s2]") && errors[0].contains("\"head_ax\" [N]"), "{errors:#?}");

    let short = &table[..13];
    let errors = check_output_table(&seated, source, short).unwrap_err();
    assert!(errors[0].contains("14 output variables, but the output table in src/models/seated_human/outputs.rs has 13 rows"), "{errors:#?}");
}
