//! Filling a [`TelemetryFrame`] from the simulated world: both vessels' poses and hull blocks, the
//! towline along its solved shape, the force arrows (the line's pull on the ship, each ASD's
//! thrust, the tug's hull force) and the scalar series an escort analysis looks at.

use tugsim_sim::units::{m_s_to_kn, n_to_tonnes};
use tugsim_sim::vessel::VesselModel;
use tugsim_sim::world::World;

use crate::telemetry::{ArrowFrame, LineFrame, TelemetryFrame, VesselFrame};

/// Number of points drawn along a catenary.
const LINE_POINTS: usize = 24;

/// The frame for the world's current state.
pub fn telemetry_frame(world: &World) -> TelemetryFrame {
    let mut f = TelemetryFrame { time_s: world.time_s(), step: world.step_index(), ..TelemetryFrame::default() };
    for (i, v) in world.vessels().iter().enumerate() {
        let x = world.vessel_state(i);
        let (length, beam, depth, draught) = v.dimensions();
        f.vessels.push(VesselFrame {
            name: v.name.clone(),
            position_ned_m: [x[0], x[1], x[2]],
            euler_rad: [x[3], x[4], x[5]],
            length_m: length,
            beam_m: beam,
            depth_m: depth,
            draught_m: draught,
        });
        f.scalars.push((format!("{}/speed_kn", v.name), m_s_to_kn(x[6].hypot(x[7]))));
        f.scalars.push((format!("{}/heading_deg", v.name), tugsim_sim::units::wrap_to_pi(x[5]).to_degrees()));
        f.scalars.push((format!("{}/heel_deg", v.name), x[3].to_degrees()));
        f.scalars.push((format!("{}/yaw_rate_deg_s", v.name), x[11].to_degrees()));
        for (name, at, force) in world.propulsor_forces_ned(i) {
            f.arrows.push(ArrowFrame {
                path: format!("{}/thrust/{name}", v.name),
                origin_ned_m: at.to_array(),
                force_ned_n: force.to_array(),
            });
        }
        if let VesselModel::Tug(t) = &v.model {
            f.arrows.push(ArrowFrame {
                path: format!("{}/hull_force", v.name),
                origin_ned_m: [x[0], x[1], x[2]],
                force_ned_n: world.hull_force_ned(i).to_array(),
            });
            for (k, u) in t.units.iter().enumerate() {
                let ux = &x[tugsim_sim::tug::Tug::unit_range(k)];
                f.scalars.push((format!("{}/{}/rpm", v.name, u.name), ux[tugsim_sim::tug::asd::SHAFT] * 60.0 / std::f64::consts::TAU));
                f.scalars.push((
                    format!("{}/{}/azimuth_deg", v.name, u.name),
                    tugsim_sim::units::wrap_to_pi(ux[tugsim_sim::tug::asd::AZIMUTH]).to_degrees(),
                ));
            }
        }
    }
    for (k, line) in world.towlines().iter().enumerate() {
        let st = &world.line_states()[k];
        let t = n_to_tonnes(st.max_tension_n());
        f.lines.push(LineFrame {
            name: line.name.clone(),
            points_ned_m: world.line_shape_ned(k, LINE_POINTS).iter().map(|p| p.to_array()).collect(),
            tension_t: t,
            fraction_mbl: st.max_tension_n() / line.props.mbl_n,
            broken: line.broken,
        });
        f.scalars.push((format!("{}/tension_t", line.name), t));
        let (steer, brake) = world.steering_braking_n(k);
        f.scalars.push(("forces/steering_t".into(), n_to_tonnes(steer)));
        f.scalars.push(("forces/braking_t".into(), n_to_tonnes(brake)));
        if let tugsim_sim::towline::coupling::LineEnd::Vessel { index, point_in_body } = &line.a {
            let xs = world.vessel_state(*index);
            let at = tugsim_sim::kinematics::point_in_world(&[xs[0], xs[1], xs[2], xs[3], xs[4], xs[5]], *point_in_body);
            f.arrows.push(ArrowFrame {
                path: format!("{}/towline_force", world.vessels()[*index].name),
                origin_ned_m: at.to_array(),
                force_ned_n: st.force_a_ned.to_array(),
            });
        }
    }
    f
}
