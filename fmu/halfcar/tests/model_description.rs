//! The committed modelDescription.xml is the one the variable table generates, the table
//! is legal FMI 2.0.4, and the library's GUID is the file's.

use std::path::Path;

use fmi2_export::Model;
use halfcar_fmu::HalfCar;

const REFRESH: &str =
    "UPDATE_MODEL_DESCRIPTION=1 cargo test -p halfcar-fmu --test model_description";

#[test]
fn the_variable_table_is_legal_fmi() {
    if let Err(problems) = HalfCar::description().validate() {
        panic!("modelDescription problems:\n{}", problems.join("\n"));
    }
}

#[test]
fn the_committed_model_description_is_fresh() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription/HalfCar.xml");
    let generated = HalfCar::description().to_xml();
    let documentation = Path::new(env!("CARGO_MANIFEST_DIR")).join("documentation/index.html");
    let page = halfcar_fmu::documentation::index_html(&HalfCar::description());
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::write(&path, &generated).expect("write modelDescription.xml");
        std::fs::write(&documentation, &page).expect("write index.html");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        std::fs::read_to_string(&documentation).unwrap_or_default() == page,
        "fmu/halfcar/documentation/index.html is stale. Refresh it with\n    {REFRESH}"
    );
    assert!(
        committed == generated,
        "modelDescription/HalfCar.xml is stale: the variable table changed. \
         Refresh it with\n    {REFRESH}\nthen rebuild (the GUID is compiled in) and commit it."
    );
    assert_eq!(
        halfcar_fmu::guid(),
        fmi2_export::description::guid_of(&generated).unwrap()
    );
}

#[test]
fn the_readme_lists_every_variable() {
    let readme =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../README.md"))
            .expect("fmu/README.md");
    for v in HalfCar::description().variables {
        let row = format!("| `{}` | {} |", v.name, v.value_reference);
        assert!(readme.contains(&row), "fmu/README.md has no row {row}");
    }
}

/// Each variant's committed modelDescription.xml and documentation are the ones its start
/// values generate, its GUID is the library's for that variant, and it differs from
/// HalfCar's only in the identifier, the description text, the default experiment and the
/// start values of its settings.
#[test]
fn every_variant_is_fresh_and_differs_only_in_its_start_values() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let own = HalfCar::description();
    for (index, variant) in halfcar_fmu::variants::VARIANTS.iter().enumerate() {
        let description = halfcar_fmu::variants::description(variant);
        if let Err(problems) = description.validate() {
            panic!("{}: {}", variant.identifier, problems.join("\n"));
        }
        let generated = description.to_xml();
        let page = halfcar_fmu::documentation::index_html(&description);
        let xml_path = root.join(format!("modelDescription/{}.xml", variant.identifier));
        let page_path = root.join(format!(
            "fmu/halfcar/documentation/variants/{}/index.html",
            variant.identifier
        ));
        if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
            std::fs::create_dir_all(page_path.parent().unwrap()).expect("documentation folder");
            std::fs::write(&xml_path, &generated).expect("write the variant's XML");
            std::fs::write(&page_path, &page).expect("write the variant's page");
            continue;
        }
        assert!(
            std::fs::read_to_string(&xml_path).unwrap_or_default() == generated,
            "{} is stale. Refresh it with\n    {REFRESH}",
            xml_path.display()
        );
        assert!(
            std::fs::read_to_string(&page_path).unwrap_or_default() == page,
            "{} is stale. Refresh it with\n    {REFRESH}",
            page_path.display()
        );
        assert_eq!(
            HalfCar::variant_guid(index),
            fmi2_export::description::guid_of(&generated)
        );
        assert_ne!(HalfCar::variant_guid(index), Some(HalfCar::guid()));
        if let Err(problems) = variant.check(&own, &description) {
            panic!("{}:\n{}", variant.identifier, problems.join("\n"));
        }
    }
}
