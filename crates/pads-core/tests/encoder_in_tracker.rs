//! The gimbal encoder simulator feeds the tracker's along-scan noise (issue: "the resulting
//! encoder noise feeds the star tracker's error budget entry"): `tracker.encoder` adds the
//! configuration's simulated 1σ readout error in quadrature, exactly as writing the combined
//! noise by hand would.

use pads_core::Scenario;
use pads_core::catalog::Catalog;
use pads_core::encoder::{self, EncoderConfig, Variant};

fn resolve(json: &str) -> pads_core::ResolvedScenario {
    Scenario::from_json(json).unwrap().resolve().unwrap()
}

#[test]
fn encoder_readout_adds_in_quadrature_to_the_along_scan_noise() {
    for (name, variant) in [
        ("as_built", Variant::AsBuilt),
        ("both_fixes", Variant::BothFixes),
    ] {
        let with = resolve(&format!(r#"{{"tracker": {{"encoder": "{name}"}}}}"#));
        let e = with.tracker.encoder.expect("encoder resolved");
        // The cached figure is the simulator's, for the default encoder.
        assert_eq!(
            e.sigma_arcsec,
            encoder::noise_quantization_1sigma_arcsec(&EncoderConfig::default(), variant)
        );
        assert!(e.sigma_arcsec > 0.0);
        let combined = 3.0f64.hypot(e.sigma_arcsec);
        let by_hand = resolve(&format!(
            r#"{{"tracker": {{"noise_cross_scan_arcsec": 3, "noise_along_scan_arcsec": {combined}}}}}"#
        ));
        let cat = Catalog::hipparcos();
        let a = pads_core::covariance::run(
            &with.covariance_config(),
            &pads_core::analysis::schedule(&with, &cat),
        )
        .unwrap();
        let b = pads_core::covariance::run(
            &by_hand.covariance_config(),
            &pads_core::analysis::schedule(&by_hand, &cat),
        )
        .unwrap();
        assert_eq!(a.mean_sigma_arcsec, b.mean_sigma_arcsec);
        let base = resolve("{}");
        let c = pads_core::covariance::run(
            &base.covariance_config(),
            &pads_core::analysis::schedule(&base, &cat),
        )
        .unwrap();
        // More along-scan noise: roll (the along-scan axis) is worse.
        assert!(a.mean_sigma_arcsec[0] > c.mean_sigma_arcsec[0]);
        let bud = pads_core::analysis::budget(&with, &pads_core::analysis::schedule(&with, &cat))
            .unwrap();
        assert!(
            bud.notes
                .iter()
                .any(|n| n.contains(name) && n.contains("Noise-Quantization")),
            "{:?}",
            bud.notes
        );
    }
    // The fixes buy a smaller readout error.
    assert!(
        encoder::default_readout_sigma_arcsec(Variant::BothFixes)
            < encoder::default_readout_sigma_arcsec(Variant::AsBuilt)
    );
    let err = Scenario::from_json(r#"{"tracker": {"encoder": "perfect"}}"#).unwrap_err();
    assert_eq!(err.errors()[0].field, "tracker.encoder");
}
