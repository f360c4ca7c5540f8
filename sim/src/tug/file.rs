//! Reading a tug vessel file (`kind = "asd_tug"`), e.g. `assets/vessels/tugs/rastar_3200w.toml`.
//! Hull-form tables are given in x/L_WL so that one set of shapes serves several sizes.
//! Impossible designs (negative draught, a propeller that does not fit the draught, a missing
//! engine, ...) are reported with file, line and field.

use std::f64::consts::TAU;
use std::sync::Arc;

use glam::DVec3;

use super::asd::{AsdUnit, AzimuthDrive, Engine, Interaction, NozzleForce, ShaftLine, UnitControl};
use super::geometry::{HullGeometry, Hydrostatics, Table1d};
use super::gz::{DownfloodingPoint, GzCurve, SectionSpec, StabilityWatch};
use super::hull::{CrossFlowTable, HeelDerivatives, Resistance, TugHull};
use super::{Tug, TugParticulars};
use crate::body::Body6;
use crate::config::{Check, Table};
use crate::hydrostatics::{Restoring, RollRestoring};
use crate::propeller::composite::{CompositeOptions, QuadrantScales};
use crate::propeller::fourier::RoddyTable;
use crate::propeller::ka470::Ka470Poly;
use crate::propeller::stopgap::Ka470StopGap;
use crate::propeller::{FourQuadrantCurves, open_water};
use crate::rigid_body::MassProperties;
use crate::roll_damping::{IkedaInput, RollDampingTable};
use crate::units::{GRAVITY, NU_SEA_WATER};

fn read_text(t: &Table<'_>, key: &str) -> Option<String> {
    let rel = t.string(key)?;
    let path = t.document().resolve(rel);
    match std::fs::read_to_string(&path) {
        Ok(s) => Some(s),
        Err(e) => {
            t.report(key, format!("cannot read {}: {e}", path.display()));
            None
        }
    }
}

fn table(t: &Table<'_>, xk: &str, yk: &str, scale_x: f64, scale_y: f64) -> Option<Table1d> {
    let x = t.numbers(xk, Check::Range(-0.6, 0.6))?;
    let y = t.numbers(yk, Check::NonNegative)?;
    match Table1d::new(x.iter().map(|v| v * scale_x).collect(), y.iter().map(|v| v * scale_y).collect()) {
        Ok(tb) => Some(tb),
        Err(e) => {
            t.report(xk, e.to_string());
            None
        }
    }
}

/// Reads the tug from the root table of its file.
pub fn read_tug(root: &Table<'_>) -> Option<Tug> {
    let type_name = root.opt_table("vessel").and_then(|v| {
        let _ = v.opt_string("kind");
        v.allow(&["description", "source"]);
        let n = v.string("name").map(str::to_string);
        v.finish();
        n
    });

    let p = root.table("principal")?;
    let loa = p.number("loa_m", Check::Range(3.0, 200.0));
    let lwl = p.number("lwl_m", Check::Range(3.0, 200.0));
    let beam = p.number("beam_m", Check::Range(1.0, 60.0));
    let beam_wl = p.number("beam_wl_m", Check::Range(1.0, 60.0));
    let depth = p.number("depth_m", Check::Range(0.5, 30.0));
    let t_h = p.number("canoe_draught_m", Check::Range(0.2, 20.0));
    let t_max = p.number("max_draught_m", Check::Range(0.2, 25.0));
    let cb = p.number("block_coefficient", Check::Range(0.3, 0.9));
    let rho = p.number_or("rho_kg_m3", crate::units::RHO_SEA_WATER, Check::Range(990.0, 1040.0));
    if let (Some(a), Some(b)) = (t_h, t_max)
        && b < a
    {
        p.report("max_draught_m", format!("the draught to the bottom of the skeg ({b} m) is less than the canoe-body draught ({a} m)"));
    }
    if let (Some(d), Some(t)) = (depth, t_h)
        && d <= t
    {
        p.report("depth_m", format!("depth {d} m must exceed the canoe-body draught {t} m (no freeboard)"));
    }
    if let (Some(l), Some(o)) = (lwl, loa)
        && l > o
    {
        p.report("lwl_m", format!("waterline length {l} m exceeds the length overall {o} m"));
    }
    p.finish();

    let g = root.table("geometry")?;
    let (l, th, bwl, skeg_depth) = (lwl?, t_h?, beam_wl?, t_max? - t_h?);
    let draught = table(&g, "draught_x_over_l", "draught_over_canoe_draught", l, th);
    let beam_t = table(&g, "beam_x_over_l", "beam_over_beam_wl", l, bwl);
    let skeg = table(&g, "skeg_x_over_l", "skeg_depth_over_skeg", l, skeg_depth);
    let strips = g.number_or("strips", 40.0, Check::Range(10.0, 400.0)) as usize;
    g.finish();

    let m = root.table("mass")?;
    let kg = m.number("kg_m", Check::Range(0.1, 30.0));
    let x_g = m.number_or("x_g_m", 0.0, Check::Range(-50.0, 50.0));
    let kxx = m.number("k_xx_over_beam_wl", Check::Range(0.1, 1.0));
    let kyy = m.number("k_yy_over_lwl", Check::Range(0.1, 1.0));
    let kzz = m.number("k_zz_over_lwl", Check::Range(0.1, 1.0));
    m.finish();

    let a = root.table("added_mass")?;
    let c22 = a.number("c22", Check::Range(0.01, 5.0));
    let surge_ratio = a.number("surge_over_mass", Check::Range(0.0, 2.0));
    let roll_extra = a.number("roll_extra_over_ixx", Check::Range(0.0, 5.0));
    a.finish();

    let h = root.table("hydrodynamics")?;
    let cross = read_text(&h, "cross_flow_table");
    let wetted = h.number("wetted_surface_m2", Check::Range(1.0, 1e5));
    let form = h.number("form_factor", Check::Range(1.0, 2.0));
    let astern = h.number("astern_resistance_factor", Check::Range(0.5, 3.0));
    let cr_fn = h.numbers("residuary_froude", Check::Range(0.0, 3.0));
    let cr = h.numbers("residuary_cr", Check::Range(0.0, 0.5));
    let heel_proj = h.bool_or("heel_projected_draught", true);
    let heel = HeelDerivatives {
        y_phi: h.number_or("y_phi_prime", 0.0, Check::Range(-10.0, 10.0)),
        n_phi: h.number_or("n_phi_prime", 0.0, Check::Range(-10.0, 10.0)),
        k_phi: h.number_or("k_phi_prime", 0.0, Check::Range(-10.0, 10.0)),
        y_vvphi: h.number_or("y_vvphi_prime", 0.0, Check::Range(-10.0, 10.0)),
    };
    h.finish();

    let d = root.table("damping")?;
    let zeta3 = d.number("heave_zeta", Check::Range(0.0, 2.0));
    let zeta5 = d.number("pitch_zeta", Check::Range(0.0, 2.0));
    let cmid = d.number("midship_coefficient", Check::Range(0.5, 1.0));
    let amps = d.opt_numbers("ikeda_amplitudes_deg", Check::Range(0.1, 45.0)).unwrap_or_else(|| vec![5.0, 15.0]);
    let speed_scale = d.number_or("ikeda_speed_scale", 1.0, Check::Range(0.0, 10.0));
    let max_speed = d.number("roll_damping_table_max_speed_m_s", Check::Range(0.1, 30.0));
    d.finish();

    let pr = root.table("propulsion")?;
    let ka = read_text(&pr, "ka_polynomial");
    let roddy = read_text(&pr, "four_quadrant_shape");
    let dia = pr.number("diameter_m", Check::Range(0.1, 10.0));
    let pd = pr.number("pitch_ratio", Check::Range(0.6, 1.4));
    let q_scales = pr.opt_numbers("q2_q3_q4_thrust_scales", Check::Range(0.0, 3.0)).unwrap_or_else(|| vec![1.0, 1.0, 1.0]);
    let q_scales_q = pr.opt_numbers("q2_q3_q4_torque_scales", Check::Range(0.0, 3.0)).unwrap_or_else(|| vec![1.0, 1.0, 1.0]);
    let interaction = (|| {
        Some(Interaction {
            wake: pr.number("wake_fraction", Check::Range(0.0, 0.6))?,
            thrust_deduction: pr.number("thrust_deduction", Check::Range(0.0, 0.5))?,
            eta_r: pr.number("relative_rotative_efficiency", Check::Range(0.8, 1.2))?,
            gamma: [
                pr.number("gamma_v", Check::Range(0.0, 1.0))?,
                pr.number("gamma_r", Check::Range(0.0, 1.0))?,
                pr.number("gamma_p", Check::Range(0.0, 1.0))?,
            ],
            blend: {
                let (start, end) =
                    (pr.number("blend_start_deg", Check::Range(0.0, 90.0))?, pr.number("blend_end_deg", Check::Range(0.0, 180.0))?);
                if end <= start {
                    pr.report("blend_end_deg", format!("must be greater than blend_start_deg ({start}°), got {end}°"));
                    return None;
                }
                crate::blend::AngleBand::new(start.to_radians(), end.to_radians())
            },
            bollard_speed_m_s: pr.number_or("bollard_speed_m_s", 0.05, Check::Range(1e-3, 2.0)),
        })
    })();
    let nozzle = if pr.bool_or("nozzle_normal_force", true) {
        Some((
            pr.number_or("nozzle_k_n", 0.5, Check::Range(0.0, 1.0)),
            pr.number_or("duct_cd", 1.0, Check::Range(0.01, 5.0)),
            pr.number_or("duct_length_over_diameter", 0.5, Check::Range(0.05, 3.0)),
        ))
    } else {
        None
    };
    let az_rate = pr.number("azimuth_rate_deg_s", Check::Range(0.1, 100.0));
    let az_tc = pr.number("azimuth_time_constant_s", Check::Range(0.01, 60.0));
    let unit_tables = pr.tables("unit");
    let no_units = unit_tables.is_empty();
    let mut unit_specs = Vec::new();
    for ut in unit_tables {
        let name = ut.string("name").map(str::to_string);
        let pos = ut.point("position_m");
        let rot = ut.choice("rotation", &["clockwise", "counterclockwise"], None);
        if let (Some(pos), Some(l), Some(b)) = (pos, loa, beam)
            && (pos.x.abs() > 0.6 * l || pos.y.abs() > 0.6 * b)
        {
            ut.report("position_m", format!("the unit at {pos:?} m is outside the hull (|x| ≤ 0.6 LOA, |y| ≤ 0.6 B)"));
        }
        if let (Some(pos), Some(dia), Some(tmax)) = (pos, dia, t_max) {
            if pos.z + 0.5 * dia > tmax + 1e-9 {
                ut.report("position_m", format!("the propeller (D = {dia} m at z = {} m) reaches {:.2} m below the waterline, deeper than the maximum draught {tmax} m", pos.z, pos.z + 0.5 * dia));
            }
            if pos.z - 0.5 * dia < 0.1 * dia {
                ut.report(
                    "position_m",
                    format!(
                        "the propeller (D = {dia} m at z = {} m) is not submerged: its tip is {:.2} m below the waterline",
                        pos.z,
                        pos.z - 0.5 * dia
                    ),
                );
            }
        }
        unit_specs.push((name, pos, rot));
        ut.finish();
    }
    if unit_specs.len() > super::MAX_UNITS {
        pr.report("unit", format!("at most {} propulsion units are supported", super::MAX_UNITS));
    }
    if no_units {
        pr.report("unit", "a tug needs at least one [[propulsion.unit]]");
    }
    pr.finish();

    let e = root.table("engine")?;
    let power = e.number("rated_power_kw", Check::Range(10.0, 1e5));
    let rated_rpm = e.number("rated_rpm", Check::Range(10.0, 10000.0));
    let idle_rpm = e.number("idle_rpm", Check::Range(1.0, 10000.0));
    let eta_g = e.number("gear_efficiency", Check::Range(0.5, 1.0));
    let eta_s = e.number("shaft_efficiency", Check::Range(0.5, 1.0));
    let i_p = e.number("propeller_side_inertia_kg_m2", Check::Range(0.01, 1e6));
    let i_e = e.number("engine_side_inertia_kg_m2", Check::Range(0.01, 1e6));
    let cv_frac = e.number("viscous_loss_fraction", Check::Range(0.0, 0.1));
    let lag = e.number("combustion_lag_s", Check::Range(0.01, 10.0));
    let bsfc = e.number("bsfc_g_kwh", Check::Range(50.0, 1000.0));
    let kp = e.number("governor_kp", Check::Range(1e-3, 1000.0));
    let ki = e.number("governor_ki", Check::Range(0.0, 1000.0));
    let hi = e.number("high_idle_fraction", Check::Range(1.0, 1.5));
    let gear = e.opt_number("gear_ratio", Check::Range(0.1, 100.0));
    if let (Some(a), Some(b)) = (idle_rpm, rated_rpm)
        && a >= b
    {
        e.report("idle_rpm", format!("idle ({a} rpm) must be below the rated speed ({b} rpm)"));
    }
    e.finish();

    let lim = root.table("limits")?;
    let heel_limit = lim.number("escort_heel_limit_deg", Check::Range(1.0, 45.0));
    lim.finish();

    let st = root.table("stability")?;
    let bulwark = st.number("bulwark_height_m", Check::Range(0.0, 3.0));
    let bulwark_buoyant = st.bool_or("bulwark_buoyant", false);
    let df_name = st.string("downflooding_point").map(str::to_string);
    let df_pos = st.point("downflooding_position_m");
    if let Some(p) = df_pos {
        if p.z >= 0.0 {
            st.report(
                "downflooding_position_m",
                format!("the downflooding point must be above the waterline (z < 0, z is down), got z = {} m", p.z),
            );
        }
        if let Some(b) = beam
            && p.y.abs() > 0.5 * b
        {
            st.report(
                "downflooding_position_m",
                format!("the downflooding point is outside the hull: |y| = {} m > half the moulded beam {} m", p.y.abs(), 0.5 * b),
            );
        }
        if p.x.abs() > 0.5 * loa.unwrap_or(f64::INFINITY) {
            st.report("downflooding_position_m", format!("the downflooding point is outside the hull: |x| = {} m > LOA/2", p.x.abs()));
        }
    }
    st.finish();

    let tp = root.table("towing_points")?;
    let mut towing_points = Vec::new();
    for k in tp.keys() {
        if let Some(pt) = tp.point(k) {
            if let (Some(l), Some(b), Some(d)) = (loa, beam, depth)
                && (pt.x.abs() > 0.6 * l || pt.y.abs() > 0.6 * b || pt.z.abs() > 2.0 * d)
            {
                tp.report(k, format!("the towing point {pt:?} m is not on the tug (|x| ≤ 0.6 LOA, |y| ≤ 0.6 B, |z| ≤ 2 depths)"));
            }
            towing_points.push((k.to_string(), pt));
        }
    }
    tp.finish();

    if !root.diagnostics().is_empty() {
        return None;
    }
    // Assemble.
    let geometry = HullGeometry { length_m: l, draught: draught?, beam: beam_t?, skeg: skeg?, strips };
    let nabla = cb? * l * bwl * th;
    let mass_kg = rho * nabla;
    let z_g = th - kg?;
    let k = DVec3::new(kxx? * bwl, kyy? * l, kzz? * l);
    let mass = MassProperties { mass_kg, cg_m: DVec3::new(x_g, 0.0, z_g), gyradius_m: k };
    let strips_geo = geometry.strips();
    let hs = Hydrostatics::from_strips(&strips_geo, nabla, th);
    let gm_t = hs.kb_m + hs.bm_t_m - kg?;
    let gm_l = hs.kb_m + hs.bm_l_m - kg?;
    if gm_t <= 0.0 {
        root.report("mass.kg_m", format!("the tug is unstable: GM_T = KB + BM_T − KG = {gm_t:.2} m ≤ 0"));
        return None;
    }
    let weight = rho * GRAVITY * nabla;
    // Righting arm over the whole heel range from the sections (tug::gz); the dynamics use it.
    let spec = SectionSpec {
        depth_m: depth?,
        canoe_draught_m: th,
        beam_wl_m: bwl,
        deck_beam_m: beam?,
        bulwark_height_m: bulwark?,
        bulwark_buoyant,
        kg_m: kg?,
        displacement_m3: nabla,
        gm_t_m: gm_t,
        kb_m: hs.kb_m,
        downflooding: DownfloodingPoint { name: df_name?, position_m: df_pos? },
    };
    let gz = match GzCurve::compute_cached(&strips_geo, &spec) {
        Ok(c) => c,
        Err(err) => {
            root.report("stability", format!("righting-arm curve: {err}"));
            return None;
        }
    };
    let deck_edge = gz.deck_edge_rad;
    let restoring = Restoring {
        g33_n_m: rho * GRAVITY * hs.waterplane_area_m2,
        g35_n: -rho * GRAVITY * hs.waterplane_area_m2 * hs.lcf_m,
        g55_nm: weight * gm_l + rho * GRAVITY * hs.waterplane_area_m2 * hs.lcf_m * hs.lcf_m,
        displacement_weight_n: weight,
        gm_t_m: gm_t,
        roll: RollRestoring::Tabulated(gz.table.clone()),
    };
    let cross = cross?;
    let cross_table = match CrossFlowTable::from_toml_str(&cross) {
        Ok(t) => t,
        Err(msg) => {
            root.report("hydrodynamics.cross_flow_table", msg);
            return None;
        }
    };
    let cr_table = match Table1d::new(cr_fn?, cr?) {
        Ok(t) => t,
        Err(e) => {
            root.report("hydrodynamics.residuary_froude", e.to_string());
            return None;
        }
    };
    let resistance = Resistance {
        wetted_surface_m2: wetted?,
        form_factor: form?,
        astern_factor: astern?,
        residuary: cr_table,
        viscosity_m2_s: NU_SEA_WATER,
        gravity: GRAVITY,
    };
    let hull = TugHull::new(&geometry, rho, c22?, &cross_table, resistance, heel_proj, heel);
    let i_xx = mass_kg * k.x * k.x;
    let m_a = hull.added_mass(mass_kg, i_xx, surge_ratio?, roll_extra?);
    let body = match Body6::new(mass, m_a, restoring, zeta3?, zeta5?) {
        Ok(b) => b,
        Err(err) => {
            root.report("mass", err.to_string());
            return None;
        }
    };

    let (Some(ka), Some(roddy)) = (ka, roddy) else { return None };
    let (dia, pd) = (dia?, pd?);
    if q_scales.len() != 3 || q_scales_q.len() != 3 {
        root.report("propulsion", "the quadrant scale lists need three values (Q2, Q3, Q4)");
        return None;
    }
    let opts = CompositeOptions {
        thrust_scales: QuadrantScales { q2: q_scales[0], q3: q_scales[1], q4: q_scales[2] },
        torque_scales: QuadrantScales { q2: q_scales_q[0], q3: q_scales_q[1], q4: q_scales_q[2] },
        ..CompositeOptions::default()
    };
    let curves: Arc<dyn FourQuadrantCurves> = match (|| -> Result<Ka470StopGap, crate::propeller::PropellerError> {
        let poly = Ka470Poly::from_toml_str(&ka)?;
        let table = RoddyTable::from_toml_str(&roddy)?;
        Ka470StopGap::new(&poly, &table, pd, opts)
    })() {
        Ok(c) => Arc::new(c),
        Err(err) => {
            root.report("propulsion", format!("propeller model: {err}"));
            return None;
        }
    };

    let engine = Engine {
        rated_power_w: power? * 1e3,
        rated_rad_s: rated_rpm? * TAU / 60.0,
        idle_rad_s: idle_rpm? * TAU / 60.0,
        kp: kp?,
        ki: ki?,
        combustion_lag_s: lag?,
        bsfc_kg_j: bsfc? * 1e-3 / 3.6e6,
        high_idle_fraction: hi?,
    };
    // Gear ratio [D] (models.md §5.10 and correction 0.1.2): the FP screw absorbs the rated power at
    // rated engine speed at bollard, computed with the same propeller model the simulator uses.
    let (eta_g, eta_s, cv_frac) = (eta_g?, eta_s?, cv_frac?);
    let gear_ratio = match gear {
        Some(gr) => gr,
        None => match matched_gear_ratio(curves.as_ref(), &engine, dia, rho, eta_g, eta_s, cv_frac) {
            Some(gr) => gr,
            None => {
                root.report("engine", "no gear ratio lets the propeller absorb the rated power at bollard");
                return None;
            }
        },
    };
    let q_s_rated = gear_ratio * eta_g * engine.rated_torque_nm();
    let omega_p_rated = engine.rated_rad_s / gear_ratio;
    let shaft = ShaftLine {
        gear_ratio,
        eta_gear: eta_g,
        eta_shaft: eta_s,
        inertia_propeller_kg_m2: i_p?,
        inertia_engine_kg_m2: i_e?,
        viscous_nm_s: cv_frac * q_s_rated / omega_p_rated,
    };
    let (interaction, az_rate, az_tc) = (interaction?, az_rate?, az_tc?);
    let mut units = Vec::new();
    for (name, pos, rot) in unit_specs {
        units.push(AsdUnit {
            name: name?,
            position_m: pos?,
            rotation_sign: if rot? == "clockwise" { 1.0 } else { -1.0 },
            diameter_m: dia,
            curves: curves.clone(),
            interaction: interaction.clone(),
            nozzle: nozzle.map(|(k_n, cd, lr)| NozzleForce { k_n, duct_cd: cd, duct_length_m: lr * dia }),
            azimuth: AzimuthDrive { time_constant_s: az_tc, max_rate_rad_s: az_rate.to_radians() },
            shaft: shaft.clone(),
            engine: engine.clone(),
            rho,
        });
    }

    if amps.len() != 2 {
        root.report("damping.ikeda_amplitudes_deg", "expected two roll amplitudes [small, large] in degrees");
        return None;
    }
    let m_total = body.total_mass_matrix();
    let omega_roll = (body.restoring.g44_nm() / m_total[3][3]).sqrt();
    let ikeda = IkedaInput {
        lpp_m: l,
        beam_m: bwl,
        draught_m: th,
        block_coefficient: cb?,
        midship_coefficient: cmid?,
        og_m: z_g,
        bilge_keel_length_m: 0.0,
        bilge_keel_height_m: 0.0,
        speed_m_s: 0.0,
        rho_kg_m3: rho,
        kinematic_viscosity_m2_s: NU_SEA_WATER,
        wave_speed_ratio_cap: 12.0,
        wave_damping_hat_cap: 0.005,
        speed_terms_scale: speed_scale,
    };
    let max_speed = max_speed?;
    let speeds: Vec<f64> = (0..=((max_speed / 0.25).ceil() as usize)).map(|i| (i as f64 * 0.25).min(max_speed)).collect();
    let mut speeds_dedup = speeds.clone();
    speeds_dedup.dedup();
    let roll_damping =
        match RollDampingTable::with_amplitudes(&ikeda, omega_roll, amps[0].to_radians(), amps[1].to_radians(), &speeds_dedup) {
            Ok(t) => t,
            Err(err) => {
                root.report("damping", format!("roll damping (simplified Ikeda) failed: {err}"));
                return None;
            }
        };
    let n_units = units.len();
    Some(Tug {
        type_name: type_name?,
        body,
        hull,
        units,
        controls: vec![UnitControl::default(); n_units],
        roll_damping,
        particulars: TugParticulars {
            loa_m: loa?,
            lwl_m: l,
            beam_m: beam?,
            beam_wl_m: bwl,
            depth_m: depth?,
            draught_m: th,
            max_draught_m: t_max?,
            deck_edge_rad: deck_edge,
            heel_limit_rad: heel_limit?.to_radians(),
        },
        towing_points,
        gz: Arc::new(gz),
        stability_watch: StabilityWatch::default(),
    })
}

/// Gear ratio at which the propeller at bollard (V_a = 0) absorbs the engine's rated torque at
/// rated speed, after gear and shaft losses and the viscous term.
pub fn matched_gear_ratio(
    curves: &dyn FourQuadrantCurves,
    engine: &Engine,
    diameter_m: f64,
    rho: f64,
    eta_g: f64,
    eta_s: f64,
    cv_frac: f64,
) -> Option<f64> {
    let q_rated = engine.rated_torque_nm();
    let f = |i: f64| {
        let n = engine.rated_rad_s / i / TAU;
        let q = open_water(curves, n, 0.0, diameter_m, rho).torque_nm;
        i * eta_g * q_rated * (eta_s - cv_frac) - q
    };
    let (mut lo, mut hi) = (0.5, 100.0);
    if f(lo) > 0.0 || f(hi) < 0.0 {
        return None;
    }
    for _ in 0..100 {
        let m = 0.5 * (lo + hi);
        if f(m) < 0.0 {
            lo = m;
        } else {
            hi = m;
        }
    }
    Some(0.5 * (lo + hi))
}
