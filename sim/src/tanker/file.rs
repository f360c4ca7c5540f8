//! Reading a tanker vessel file (`kind = "mmg_tanker"`), e.g. `assets/vessels/kvlcc2.toml`.
//! Every problem is reported with file, line, field and what was expected.

use std::sync::Arc;

use glam::DVec3;

use super::hull::{LowSpeedBlend, MmgHull, MmgHullDerivatives};
use super::propulsion::{ShaftState, TankerPropulsion};
use super::rudder::MmgRudder;
use super::{Particulars, SteeringGear, Tanker};
use crate::body::Body6;
use crate::config::{Check, Document, Table};
use crate::hydrostatics::{Restoring, RollRestoring};
use crate::linalg::ZERO6;
use crate::propeller::bseries::{BSeriesPoly, ScrewGeometry};
use crate::propeller::composite::CompositeOptions;
use crate::propeller::fourier::RoddyTable;
use crate::propeller::tanker4q::{MmgThrustPolynomial, TankerCurveParams, TankerPropellerCurves, bseries_kq0};
use crate::rigid_body::MassProperties;
use crate::roll_damping::{IkedaInput, RollDampingTable};
use crate::units::{GRAVITY, NU_SEA_WATER};

/// Reads the tanker from the root table of its vessel file. Returns `None` when problems were
/// reported to the table's diagnostics.
pub fn read_tanker(root: &Table<'_>) -> Option<Tanker> {
    let doc = root.document();
    let vessel = root.table("vessel");
    let type_name = vessel.as_ref().and_then(|v| {
        let _ = v.opt_string("kind");
        v.allow(&["description", "source"]);
        v.string("name").map(str::to_string)
    });
    if let Some(v) = vessel {
        v.finish();
    }

    let p = root.table("principal")?;
    let lpp = p.number("lpp_m", Check::Range(0.1, 2000.0));
    let beam = p.number("beam_m", Check::Range(0.01, 500.0));
    let depth = p.number("depth_m", Check::Range(0.01, 200.0));
    let draught = p.number("draught_m", Check::Range(0.01, 100.0));
    let nabla = p.number("displacement_m3", Check::Range(1e-3, 1e7));
    let cb = p.number("block_coefficient", Check::Range(0.3, 1.0));
    let cmid = p.number("midship_coefficient", Check::Range(0.5, 1.0));
    let rho = p.number_or("rho_kg_m3", crate::units::RHO_SEA_WATER, Check::Range(990.0, 1040.0));
    p.allow(&["lwl_m"]);
    let _ = p.opt_number("lwl_m", Check::Range(0.1, 2000.0));
    p.finish();

    let m = root.table("mass")?;
    let x_g = m.number("x_g_m", Check::Range(-1000.0, 1000.0));
    let kg = m.number("kg_m", Check::Range(1e-3, 200.0));
    let kxx = m.number("k_xx_m", Check::Range(1e-3, 1000.0));
    let kyy = m.number("k_yy_m", Check::Range(1e-3, 1000.0));
    let kzz = m.number("k_zz_m", Check::Range(1e-3, 1000.0));
    m.finish();

    let a = root.table("added_mass")?;
    let mx_p = a.number("m_x_prime", Check::Range(0.0, 5.0));
    let my_p = a.number("m_y_prime", Check::Range(0.0, 5.0));
    let jz_p = a.number("j_z_prime", Check::Range(0.0, 5.0));
    let a33 = a.number("a33_over_mass", Check::Range(0.0, 10.0));
    let a44 = a.number("a44_over_ixx", Check::Range(0.0, 10.0));
    let a55 = a.number("a55_over_iyy", Check::Range(0.0, 10.0));
    a.finish();

    let h = root.table("hydrostatics")?;
    let awp = h.number("waterplane_area_m2", Check::Range(1e-3, 1e6));
    let lcf = h.number("lcf_m", Check::Range(-1000.0, 1000.0));
    let gmt = h.number("gm_t_m", Check::Range(1e-3, 100.0));
    let bmt = h.number("bm_t_m", Check::Range(1e-3, 1000.0));
    let gml = h.number("gm_l_m", Check::Range(1e-3, 1e5));
    let roll_law = h.choice("roll_restoring", &["linear", "wall_sided"], Some("wall_sided"));
    h.finish();

    let d = root.table("damping")?;
    let zeta3 = d.number("heave_zeta", Check::Range(0.0, 2.0));
    let zeta5 = d.number("pitch_zeta", Check::Range(0.0, 2.0));
    let amps = d.opt_numbers("ikeda_amplitudes_deg", Check::Range(0.1, 45.0));
    let speed_scale = d.number_or("ikeda_speed_scale", 1.0, Check::Range(0.0, 10.0));
    let bk_len = d.number_or("bilge_keel_length_m", 0.0, Check::Range(0.0, 1000.0));
    let bk_h = d.number_or("bilge_keel_height_m", 0.0, Check::Range(0.0, 10.0));
    let max_speed = d.number("roll_damping_table_max_speed_m_s", Check::Range(0.1, 30.0));
    d.finish();

    let hull_t = root.table("mmg_hull")?;
    let get = |k: &str| hull_t.number(k, Check::Range(-10.0, 10.0));
    let derivs = (|| {
        Some(MmgHullDerivatives {
            r0: get("r0_prime")?,
            x_vv: get("x_vv_prime")?,
            x_vr: get("x_vr_prime")?,
            x_rr: get("x_rr_prime")?,
            x_vvvv: get("x_vvvv_prime")?,
            y_v: get("y_v_prime")?,
            y_r: get("y_r_prime")?,
            y_vvv: get("y_vvv_prime")?,
            y_vvr: get("y_vvr_prime")?,
            y_vrr: get("y_vrr_prime")?,
            y_rrr: get("y_rrr_prime")?,
            n_v: get("n_v_prime")?,
            n_r: get("n_r_prime")?,
            n_vvv: get("n_vvv_prime")?,
            n_vvr: get("n_vvr_prime")?,
            n_vrr: get("n_vrr_prime")?,
            n_rrr: get("n_rrr_prime")?,
        })
    })();
    hull_t.finish();

    let ls = root.table("low_speed")?;
    let u1 = ls.number("u1_m_s", Check::Range(1e-3, 20.0));
    let u2 = ls.number("u2_m_s", Check::Range(1e-3, 20.0));
    let b0 = ls.number("drift_start_deg", Check::Range(0.0, 90.0));
    let b1 = ls.number("drift_end_deg", Check::Range(0.0, 180.0));
    let cd = ls.number("cross_flow_cd", Check::Range(0.01, 5.0));
    if let (Some(u1), Some(u2)) = (u1, u2)
        && u2 <= u1
    {
        ls.report("u2_m_s", format!("must be greater than u1_m_s = {u1}"));
    }
    ls.finish();

    let pr = root.table("propeller")?;
    let dp = pr.number("diameter_m", Check::Range(0.01, 20.0));
    let pd = pr.number("pitch_ratio", Check::Range(0.5, 1.4));
    let ear = pr.number("blade_area_ratio", Check::Range(0.3, 1.05));
    let z = pr.number("blades", Check::Range(2.0, 7.0));
    let hand = pr.choice("handedness", &["right", "left"], None);
    let t_p = pr.number("t_p", Check::Range(0.0, 0.6));
    let w_p0 = pr.number("w_p0", Check::Range(0.0, 0.8));
    let k0 = pr.number("k0", Check::Range(1e-4, 2.0));
    let k1 = pr.number("k1", Check::Range(-5.0, 5.0));
    let k2 = pr.number("k2", Check::Range(-5.0, 5.0));
    let xp = pr.number("x_p_prime", Check::Range(-1.0, 1.0));
    let c1 = pr.number("wake_c1", Check::Range(0.0, 10.0));
    let c2p = pr.number("wake_c2_plus", Check::Range(1e-3, 10.0));
    let c2m = pr.number("wake_c2_minus", Check::Range(1e-3, 10.0));
    let table_file = pr.string("four_quadrant_table");
    let poly_file = pr.string("bseries_polynomial");
    pr.finish();
    let curves = match (table_file, poly_file, pd, ear, z, k0, k1, k2) {
        (Some(tf), Some(pf), Some(pd), Some(ear), Some(z), Some(k0), Some(k1), Some(k2)) => {
            load_curves(root, doc, tf, pf, pd, ear, z, k0, k1, k2)
        }
        _ => None,
    };

    let ru = root.table("rudder")?;
    let area = ru.number("area_m2", Check::Range(1e-5, 1e4));
    let t_r = ru.number("t_r", Check::Range(0.0, 1.0));
    let a_h = ru.number("a_h", Check::Range(0.0, 1.0));
    let x_h_p = ru.number("x_h_prime", Check::Range(-1.0, 1.0));
    let x_r_p = ru.number("x_r_prime", Check::Range(-1.0, 1.0));
    let eps = ru.number("epsilon", Check::Range(0.01, 10.0));
    let kappa = ru.number("kappa", Check::Range(0.0, 2.0));
    let eta = ru.number("eta", Check::Range(0.0, 2.0));
    let l_r = ru.number("l_r_prime", Check::Range(-2.0, 2.0));
    let g_m = ru.number("gamma_r_minus", Check::Range(0.0, 2.0));
    let g_p = ru.number("gamma_r_plus", Check::Range(0.0, 2.0));
    let f_alpha = ru.number("f_alpha", Check::Range(0.01, 20.0));
    let z_h = ru.number("z_h_m", Check::Range(-100.0, 100.0));
    let z_r = ru.number("z_r_m", Check::Range(-100.0, 100.0));
    let stall = ru.number_or("stall_angle_deg", 35.0, Check::Range(5.0, 90.0));
    ru.allow(&["span_m"]);
    let _ = ru.opt_number("span_m", Check::Range(1e-3, 100.0));
    ru.finish();

    let sg = root.table("steering_gear")?;
    let limit = sg.number("limit_deg", Check::Range(1.0, 90.0));
    let rate = sg.number("rate_deg_s", Check::Range(0.01, 100.0));
    let tc = sg.number("time_constant_s", Check::Range(1e-3, 1000.0));
    sg.finish();

    let en = root.table("engine")?;
    let service_kn = en.number("service_speed_kn", Check::Range(0.1, 40.0));
    let rps_tc = en.number("rps_time_constant_s", Check::Range(1e-3, 1000.0));
    let full_change = en.number("full_rpm_change_time_s", Check::Range(1e-3, 10000.0));
    let spin_down = en.number("failure_spin_down_s", Check::Range(1e-3, 10000.0));
    let shaft_i = en.number("shaft_inertia_kg_m2", Check::Range(1e-9, 1e9));
    let shaft_c = en.number("shaft_viscous_nm_s", Check::Range(0.0, 1e9));
    en.finish();

    let tp = root.table("towing_points")?;
    let mut towing_points = Vec::new();
    for k in tp.keys() {
        if let Some(pt) = tp.point(k) {
            towing_points.push((k.to_string(), pt));
        }
    }
    if let (Some(l), Some(b), Some(d), Some(t)) = (lpp, beam, depth, draught) {
        for (k, pt) in &towing_points {
            let inside = pt.x.abs() <= 0.6 * l && pt.y.abs() <= 0.6 * b && pt.z >= -(d - t) - 0.5 * d && pt.z <= t;
            if !inside {
                tp.report(k, format!("the towing point {pt:?} m is not on the hull (|x| ≤ 0.6 L, |y| ≤ 0.6 B, from 1.5 depths above the waterline to the keel)"));
            }
        }
    }
    tp.finish();

    // All numbers present: assemble.
    let (lpp, beam, depth, draught, nabla, cb, cmid) = (lpp?, beam?, depth?, draught?, nabla?, cb?, cmid?);
    let (x_g, kg, kxx, kyy, kzz) = (x_g?, kg?, kxx?, kyy?, kzz?);
    let mass_kg = rho * nabla;
    let z_g = draught - kg;
    let mass = MassProperties { mass_kg, cg_m: DVec3::new(x_g, 0.0, z_g), gyradius_m: DVec3::new(kxx, kyy, kzz) };
    let q_mass = 0.5 * rho * lpp * lpp * draught;
    let (m_x, m_y, j_z) = (q_mass * mx_p?, q_mass * my_p?, 0.5 * rho * lpp.powi(4) * draught * jz_p?);
    let i_xx = mass_kg * kxx * kxx;
    let i_yy = mass_kg * kyy * kyy;
    let mut m_a = ZERO6;
    m_a[0][0] = m_x;
    m_a[1][1] = m_y;
    m_a[2][2] = a33? * mass_kg;
    m_a[3][3] = a44? * i_xx;
    m_a[4][4] = a55? * i_yy;
    m_a[5][5] = j_z;
    let (awp, lcf) = (awp?, lcf?);
    let weight = rho * GRAVITY * nabla;
    let freeboard = depth - draught;
    let restoring = Restoring {
        g33_n_m: rho * GRAVITY * awp,
        g35_n: -rho * GRAVITY * awp * lcf,
        g55_nm: weight * gml? + rho * GRAVITY * awp * lcf * lcf,
        displacement_weight_n: weight,
        gm_t_m: gmt?,
        roll: match roll_law? {
            "linear" => RollRestoring::Linear,
            _ => RollRestoring::WallSided { bm_t_m: bmt?, deck_edge_rad: (freeboard / (0.5 * beam)).atan() },
        },
    };
    let body = match Body6::new(mass, m_a, restoring, zeta3?, zeta5?) {
        Ok(b) => b,
        Err(e) => {
            root.report("mass", e.to_string());
            return None;
        }
    };

    let m_total = body.total_mass_matrix();
    let omega_roll = (body.restoring.g44_nm() / m_total[3][3]).sqrt();
    let amps = amps.unwrap_or_else(|| vec![5.0, 15.0]);
    if amps.len() != 2 {
        root.report("damping.ikeda_amplitudes_deg", "expected two roll amplitudes [small, large] in degrees");
        return None;
    }
    let ikeda = IkedaInput {
        lpp_m: lpp,
        beam_m: beam,
        draught_m: draught,
        block_coefficient: cb,
        midship_coefficient: cmid,
        og_m: z_g,
        bilge_keel_length_m: bk_len,
        bilge_keel_height_m: bk_h,
        speed_m_s: 0.0,
        rho_kg_m3: rho,
        kinematic_viscosity_m2_s: NU_SEA_WATER,
        wave_speed_ratio_cap: 12.0,
        wave_damping_hat_cap: 0.005,
        speed_terms_scale: speed_scale,
    };
    let max_speed = max_speed?;
    let speeds: Vec<f64> = (0..=24).map(|i| max_speed * f64::from(i) / 24.0).collect();
    let roll_damping = match RollDampingTable::with_amplitudes(&ikeda, omega_roll, amps[0].to_radians(), amps[1].to_radians(), &speeds) {
        Ok(t) => t,
        Err(e) => {
            root.report("damping", format!("roll damping (simplified Ikeda) failed: {e}"));
            return None;
        }
    };

    let hull = MmgHull {
        derivatives: derivs?,
        lpp_m: lpp,
        draught_m: draught,
        rho,
        low_speed: LowSpeedBlend {
            u1_m_s: u1?,
            u2_m_s: u2?,
            drift_start_rad: b0?.to_radians(),
            drift_end_rad: b1?.to_radians(),
            cross_flow_cd: cd?,
        },
    };
    let rudder = MmgRudder {
        area_m2: area?,
        t_r: t_r?,
        a_h: a_h?,
        x_h_m: x_h_p? * lpp,
        x_r_m: x_r_p? * lpp,
        epsilon: eps?,
        kappa: kappa?,
        eta: eta?,
        l_r_prime: l_r?,
        gamma_minus: g_m?,
        gamma_plus: g_p?,
        f_alpha: f_alpha?,
        z_h_m: z_h?,
        z_r_m: z_r?,
        stall_rad: stall.to_radians(),
        lpp_m: lpp,
        propeller_diameter_m: dp?,
        rho,
    };
    let full_change = full_change?;
    let mut propulsion = TankerPropulsion {
        diameter_m: dp?,
        thrust_deduction: t_p?,
        wake_fraction: w_p0?,
        x_p_prime: xp?,
        wake_c1: c1?,
        wake_c2_plus: c2p?,
        wake_c2_minus: c2m?,
        rotation_sign: if hand? == "right" { 1.0 } else { -1.0 },
        curves: Arc::new(curves?),
        rps_time_constant_s: rps_tc?,
        rps_rate_limit: 1.0,
        spin_down_s: spin_down?,
        shaft_inertia_kg_m2: shaft_i?,
        shaft_viscous_nm_s: shaft_c?,
        lpp_m: lpp,
        rho,
        min_speed_m_s: u1?,
    };
    let mut tanker = Tanker {
        type_name: type_name?,
        body,
        m_x,
        m_y,
        hull,
        rudder,
        propulsion: propulsion.clone(),
        steering: SteeringGear { limit_rad: limit?.to_radians(), rate_rad_s: rate?.to_radians(), time_constant_s: tc? },
        roll_damping,
        z_h_m: z_h?,
        rated_rps: 1.0,
        particulars: Particulars { lpp_m: lpp, beam_m: beam, draught_m: draught, depth_m: depth },
        towing_points,
        rudder_cmd_rad: 0.0,
        rudder_jammed: false,
        autopilot: crate::tanker::autopilot::HeadingAutopilot::default(),
        rps_cmd: 0.0,
        shaft: ShaftState::Driven,
    };
    // Rated rpm [D]: the self-propulsion rpm at the service speed, so that engine order 1.0 is
    // "full sea speed". The rps rate limit follows from the full-range change time.
    let service = crate::units::kn_to_m_s(service_kn?);
    match tanker.self_propulsion_rps(service, 0.0) {
        Some(n) => {
            tanker.rated_rps = n;
            propulsion.rps_rate_limit = n / full_change;
            tanker.propulsion = propulsion;
        }
        None => {
            root.report("engine.service_speed_kn", "no propeller speed balances the hull resistance at this speed");
            return None;
        }
    }
    Some(tanker)
}

#[allow(clippy::too_many_arguments)]
fn load_curves(
    root: &Table<'_>,
    doc: &Document,
    table_file: &str,
    poly_file: &str,
    pd: f64,
    ear: f64,
    z: f64,
    k0: f64,
    k1: f64,
    k2: f64,
) -> Option<TankerPropellerCurves> {
    let read = |f: &str, field: &str| match std::fs::read_to_string(doc.resolve(f)) {
        Ok(s) => Some(s),
        Err(e) => {
            root.report(field, format!("cannot read {}: {e}", doc.resolve(f).display()));
            None
        }
    };
    let table = read(table_file, "propeller.four_quadrant_table")?;
    let poly = read(poly_file, "propeller.bseries_polynomial")?;
    let build = || -> Result<TankerPropellerCurves, crate::propeller::PropellerError> {
        let roddy = RoddyTable::from_toml_str(&table)?;
        let bpoly = BSeriesPoly::from_toml_str(&poly)?;
        let kq0 = bseries_kq0(&bpoly, ScrewGeometry { blades: z, ear, pd })?;
        TankerPropellerCurves::new(
            &roddy,
            TankerCurveParams { pd, mmg: MmgThrustPolynomial { k0, k1, k2 }, kq0 },
            CompositeOptions::default(),
        )
    };
    match build() {
        Ok(c) => Some(c),
        Err(e) => {
            root.report("propeller", format!("four-quadrant propeller model: {e}"));
            None
        }
    }
}
