//! Integration tests of the scene renderer on a headless device (a software rasteriser is
//! enough). Without any adapter at all the tests print why and pass without checking.
//!
//! Example images are written to `$TUGSIM_RENDER_OUT`, or `render-dev` in the system temporary
//! directory.

// A test binary: functions outside #[test] may unwrap too.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::PathBuf;
use std::sync::Mutex;
use std::time::Instant;

use tugsim_render::{
    Arrow, Camera, HeadlessRenderer, HullShape, Lighting, RenderError, SceneFrame, SeaWave, Towline, Track, VesselInstance,
    project_to_pixel, render_to_png, render_to_rgba, tension_colour,
};

/// Tests share the two CPU cores; rendering one at a time keeps the timings meaningful.
static GPU: Mutex<()> = Mutex::new(());

const TANKER_POS: [f64; 3] = [10_000.0, -4_000.0, 0.0];
/// Tanker stern fairlead in the tanker's body frame (m).
const FAIRLEAD: [f64; 3] = [-158.0, 0.0, -9.4];
/// Tug towing staple in the tug's body frame (m).
const STAPLE: [f64; 3] = [13.8, 0.0, -3.4];
const LINE_LENGTH_M: f64 = 80.0;
const TANKER_COLOUR: [f32; 3] = [0.13, 0.14, 0.16];
const TUG_COLOUR: [f32; 3] = [0.92, 0.4, 0.08];

/// The render scales the pixel checks run at: full, and the floor of the trainer's automatic
/// scale (drawn at half size and enlarged by the blit the trainer shows the scene with).
const SCALES: [f64; 2] = [1.0, 0.5];

/// `frame` as the trainer shows it at render `scale`.
fn render_at(r: &mut HeadlessRenderer, frame: &SceneFrame, scale: f64) -> Vec<u8> {
    if scale >= 1.0 { r.render_rgba(frame).unwrap() } else { r.render_rgba_at_scale(frame, scale).unwrap() }
}

fn lock() -> std::sync::MutexGuard<'static, ()> {
    GPU.lock().unwrap_or_else(|e| e.into_inner())
}

/// A headless renderer, or `None` (with the reason printed) when no adapter exists at all.
fn headless(width: u32, height: u32) -> Option<HeadlessRenderer> {
    match HeadlessRenderer::new(width, height) {
        Ok(r) => {
            let info = r.adapter_info();
            println!("adapter: {} ({:?}, {:?}, driver {} {})", info.name, info.backend, info.device_type, info.driver, info.driver_info);
            Some(r)
        }
        Err(RenderError::NoAdapter(why)) => {
            println!("SKIPPED: no graphics adapter on this machine ({why})");
            None
        }
        Err(e) => panic!("headless renderer: {e}"),
    }
}

fn out_dir() -> PathBuf {
    let dir = std::env::var_os("TUGSIM_RENDER_OUT").map(PathBuf::from).unwrap_or_else(|| std::env::temp_dir().join("render-dev"));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn tug_position() -> [f64; 3] {
    [TANKER_POS[0] + FAIRLEAD[0] - LINE_LENGTH_M - STAPLE[0], TANKER_POS[1], 0.0]
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// A sagging line between two points, `n` points.
fn sagging_line(a: [f64; 3], b: [f64; 3], sag_m: f64, n: usize) -> Vec<[f64; 3]> {
    (0..n)
        .map(|i| {
            let t = i as f64 / (n - 1) as f64;
            let mut p = [0.0; 3];
            for k in 0..3 {
                p[k] = a[k] + (b[k] - a[k]) * t;
            }
            p[2] += 4.0 * sag_m * t * (1.0 - t);
            p
        })
        .collect()
}

/// The tanker heading north with the tug 80 m astern on the line, bow to the ship.
fn escort_frame(camera: Camera, tension: f32) -> SceneFrame {
    let tug = tug_position();
    let fairlead = add(TANKER_POS, FAIRLEAD);
    let staple = add(tug, STAPLE);
    SceneFrame {
        vessels: vec![
            VesselInstance { shape: HullShape::kvlcc2(), position_ned_m: TANKER_POS, euler_rad: [0.0, 0.0, 0.0], colour: TANKER_COLOUR },
            VesselInstance { shape: HullShape::escort_tug(), position_ned_m: tug, euler_rad: [0.0, 0.0, 0.0], colour: TUG_COLOUR },
        ],
        towlines: vec![Towline { points_ned_m: sagging_line(staple, fairlead, 1.5, 24), tension_fraction: tension }],
        arrows: vec![
            Arrow { origin_ned_m: fairlead, vector_ned_m: [-35.0, 0.0, 0.0], colour: [1.0, 0.85, 0.1] },
            Arrow { origin_ned_m: add(tug, [-11.0, -3.2, -2.0]), vector_ned_m: [12.0, -4.0, 0.0], colour: [0.1, 0.8, 1.0] },
            Arrow { origin_ned_m: add(tug, [-11.0, 3.2, -2.0]), vector_ned_m: [12.0, 4.0, 0.0], colour: [0.1, 0.8, 1.0] },
            Arrow { origin_ned_m: add(tug, [0.0, 0.0, -8.0]), vector_ned_m: [0.0, 14.0, 0.0], colour: [0.9, 0.25, 0.9] },
        ],
        tracks: vec![
            Track {
                points_ned_m: (0..40).map(|i| [TANKER_POS[0] - 1200.0 + 30.0 * i as f64, TANKER_POS[1], 0.0]).collect(),
                colour: [0.95, 0.95, 0.95],
            },
            Track {
                points_ned_m: (0..40)
                    .map(|i| {
                        let x = tug[0] - 1000.0 + 25.0 * i as f64;
                        [x, tug[1] + 6.0 * (x / 90.0).sin(), 0.0]
                    })
                    .collect(),
                colour: [1.0, 0.6, 0.2],
            },
        ],
        camera,
        lighting: Lighting::Day,
        time_s: 12.5,
        sea: vec![],
    }
}

fn sea_only(frame: &SceneFrame) -> SceneFrame {
    SceneFrame { vessels: vec![], towlines: vec![], arrows: vec![], tracks: vec![], ..frame.clone() }
}

fn pixel(rgba: &[u8], width: u32, p: [f64; 2]) -> [i32; 3] {
    let (x, y) = (p[0].floor() as usize, p[1].floor() as usize);
    let i = (y * width as usize + x) * 4;
    [i32::from(rgba[i]), i32::from(rgba[i + 1]), i32::from(rgba[i + 2])]
}

fn diff(a: [i32; 3], b: [i32; 3]) -> i32 {
    (a[0] - b[0]).abs() + (a[1] - b[1]).abs() + (a[2] - b[2]).abs()
}

fn top_down(centre: [f64; 3], span_m: f64) -> Camera {
    Camera::TopDown { centre_ned_m: centre, span_m, heading_up: None }
}

#[test]
fn offscreen_png_is_written_and_matches_rgba() {
    let _g = lock();
    let Some(_probe) = headless(8, 8) else { return };
    let frame = escort_frame(top_down(TANKER_POS, 600.0), 0.4);
    let path = out_dir().join("roundtrip.png");
    render_to_png(&frame, 160, 120, &path).unwrap();
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (160, 120));
    assert_eq!(info.color_type, png::ColorType::Rgba);
    let rgba = render_to_rgba(&frame, 160, 120).unwrap();
    assert_eq!(&buf[..info.buffer_size()], &rgba[..]);
}

#[test]
fn top_down_hulls_and_towline_are_where_the_projection_says() {
    let _g = lock();
    let (w, h) = (640u32, 480u32);
    let Some(mut r) = headless(w, h) else { return };
    let centre = [TANKER_POS[0] - 120.0, TANKER_POS[1], 0.0];
    let span = 480.0;
    let frame = escort_frame(top_down(centre, span), 0.0);
    for scale in SCALES {
        println!("render scale {scale}");
        top_down_checks(&render_at(&mut r, &frame, scale), &render_at(&mut r, &sea_only(&frame), scale), &frame, (w, h), centre, span);
    }
}

/// The checks of [`top_down_hulls_and_towline_are_where_the_projection_says`] on one image.
fn top_down_checks(image: &[u8], sea: &[u8], frame: &SceneFrame, (w, h): (u32, u32), centre: [f64; 3], span: f64) {
    let tug = tug_position();

    // north-up plan view: 1 m per pixel here (480 m over 480 px), east to the right
    let expected = |p: [f64; 3]| {
        let mpp = span / f64::from(h);
        [f64::from(w) / 2.0 + (p[1] - centre[1]) / mpp, f64::from(h) / 2.0 - (p[0] - centre[0]) / mpp]
    };
    let check_projection = |p: [f64; 3]| {
        let got = project_to_pixel(&frame.camera, w, h, p).unwrap();
        let want = expected(p);
        assert!((got[0] - want[0]).abs() < 1e-6 && (got[1] - want[1]).abs() < 1e-6, "projection of {p:?}: {got:?} vs {want:?}");
        got
    };

    // tanker: deck points across the parallel midbody differ from the sea
    for (x, y) in [(-60.0, 12.0), (0.0, -20.0), (60.0, 0.0)] {
        let p = check_projection([TANKER_POS[0] + x, TANKER_POS[1] + y, -9.2]);
        let d = diff(pixel(image, w, p), pixel(sea, w, p));
        assert!(d > 40, "tanker deck at ({x}, {y}) looks like sea (diff {d})");
    }
    // tanker beam edge: 1.5 beams off the centreline is sea again
    let p = check_projection([TANKER_POS[0], TANKER_POS[1] + 45.0, 0.0]);
    assert_eq!(pixel(image, w, p), pixel(sea, w, p), "sea beside the tanker");
    // tug: aft deck and forecastle
    for x in [-9.0, 8.0] {
        let p = check_projection([tug[0] + x, tug[1] + 3.5, -2.0]);
        let d = diff(pixel(image, w, p), pixel(sea, w, p));
        assert!(d > 40, "tug deck at x = {x} looks like sea (diff {d})");
    }
    // ... and the water 20 m abeam of the tug is untouched
    let p = check_projection([tug[0], tug[1] - 20.0, 0.0]);
    assert_eq!(pixel(image, w, p), pixel(sea, w, p), "sea beside the tug");
    // towline midpoint: green (slack) line over the sea
    let mid = [(tug[0] + STAPLE[0] + TANKER_POS[0] + FAIRLEAD[0]) / 2.0, TANKER_POS[1], 0.0];
    let p = check_projection(mid);
    let c = pixel(image, w, p);
    assert!(diff(c, pixel(sea, w, p)) > 60, "towline not drawn: {c:?}");
    assert!(c[1] > c[0] && c[1] > c[2], "slack line should be green: {c:?}");
}

/// Colour of the towline's midpoint seen from straight above at the given tension.
fn line_colour(r: &mut HeadlessRenderer, tension: f32) -> [i32; 3] {
    let tug = tug_position();
    let mid = [(tug[0] + STAPLE[0] + TANKER_POS[0] + FAIRLEAD[0]) / 2.0, TANKER_POS[1], 0.0];
    let frame = escort_frame(top_down(mid, 20.0), tension);
    let image = r.render_rgba(&frame).unwrap();
    let p = project_to_pixel(&frame.camera, 200, 200, mid).unwrap();
    pixel(&image, 200, p)
}

#[test]
fn towline_colour_follows_tension() {
    let _g = lock();
    let Some(mut r) = headless(200, 200) else { return };
    let slack = line_colour(&mut r, 0.0);
    let half = line_colour(&mut r, 0.5);
    let full = line_colour(&mut r, 1.0);
    println!("line colour: slack {slack:?}, half {half:?}, at MBL {full:?}");
    assert!(slack[1] > slack[0] + 40 && slack[1] > slack[2] + 40, "slack is green: {slack:?}");
    assert!(half[0] > half[2] + 80 && half[1] > half[2] + 40 && half[0] >= half[1], "half is amber: {half:?}");
    assert!(full[0] > full[1] + 80 && full[0] > full[2] + 80, "MBL is red: {full:?}");
    // the same ordering as the public colour ramp
    let ramp = tension_colour(0.5);
    assert!(ramp[0] > ramp[1] && ramp[1] > ramp[2]);
}

/// A low camera looking east at the tug's port side from 60 m.
fn beam_view(roll_rad: f64, colour: [f32; 3]) -> SceneFrame {
    let tug = [0.0, 0.0, 0.0];
    SceneFrame {
        vessels: vec![VesselInstance { shape: HullShape::escort_tug(), position_ned_m: tug, euler_rad: [roll_rad, 0.0, 0.0], colour }],
        camera: Camera::Chase { target_ned_m: [0.0, 0.0, -1.0], heading_rad: std::f64::consts::FRAC_PI_2, distance_m: 60.0, height_m: 5.0 },
        ..Default::default()
    }
}

#[test]
fn sea_hides_the_hull_below_the_waterline() {
    let _g = lock();
    let (w, h) = (480u32, 360u32);
    let Some(mut r) = headless(w, h) else { return };
    for scale in SCALES {
        println!("render scale {scale}");
        waterline_checks(&mut r, (w, h), scale);
    }
}

/// The checks of [`sea_hides_the_hull_below_the_waterline`] at one render scale.
fn waterline_checks(r: &mut HeadlessRenderer, (w, h): (u32, u32), scale: f64) {
    let blue = [0.1, 0.3, 0.8];
    let upright = beam_view(0.0, blue);
    let image = render_at(r, &upright, scale);
    let sea = render_at(r, &sea_only(&upright), scale);
    let half_beam = 0.5 * 12.8 * 0.96;
    let cam = &upright.camera;
    // topsides 0.5 m above the waterline, amidships on the port side: the tug, not the sea
    let above = project_to_pixel(cam, w, h, [0.0, -half_beam, -0.5]).unwrap();
    let c = pixel(&image, w, above);
    assert!(diff(c, pixel(&sea, w, above)) > 40, "topsides missing: {c:?}");
    assert!(c[2] > c[0], "topsides should be the tug's blue: {c:?}");
    // the same side 1.5 m below the waterline lies behind the sea surface: exactly sea
    for x in [-6.0, 0.0, 6.0] {
        let below = project_to_pixel(cam, w, h, [x, -half_beam, 1.5]).unwrap();
        assert_eq!(pixel(&image, w, below), pixel(&sea, w, below), "underwater hull visible at x = {x}");
    }
    // the tug's deckhouse stands in front of the sky/sea behind it
    let house = project_to_pixel(cam, w, h, [0.0, -3.8, -4.0]).unwrap();
    assert!(diff(pixel(&image, w, house), pixel(&sea, w, house)) > 40);

    // heeled 25° to starboard, the port bilge comes out of the water: antifouling red shows
    let heeled = beam_view(25f64.to_radians(), blue);
    let image = render_at(r, &heeled, scale);
    // a port-side point 0.6 m below the design waterline, now lifted above the sea
    let rot = |p: [f64; 3]| {
        let (s, c) = 25f64.to_radians().sin_cos();
        [p[0], p[1] * c - p[2] * s, p[1] * s + p[2] * c]
    };
    let lifted = rot([0.0, -half_beam + 0.05, 0.6]);
    assert!(lifted[2] < -0.5, "point should be above water: {lifted:?}");
    let p = project_to_pixel(cam, w, h, lifted).unwrap();
    let c = pixel(&image, w, p);
    assert!(c[0] > c[1] + 30 && c[0] > c[2] + 30, "exposed bottom should be antifouling red: {c:?}");
}

#[test]
fn tug_deck_is_in_front_of_the_sea_in_a_chase_view() {
    let _g = lock();
    let (w, h) = (640u32, 360u32);
    let Some(mut r) = headless(w, h) else { return };
    let tug = tug_position();
    let frame =
        escort_frame(Camera::Chase { target_ned_m: add(tug, [10.0, 0.0, 0.0]), heading_rad: 0.0, distance_m: 70.0, height_m: 25.0 }, 0.8);
    for scale in SCALES {
        println!("render scale {scale}");
        chase_checks(&render_at(&mut r, &frame, scale), &render_at(&mut r, &sea_only(&frame), scale), &frame, (w, h), tug);
    }
}

/// The checks of [`tug_deck_is_in_front_of_the_sea_in_a_chase_view`] on one image.
fn chase_checks(image: &[u8], sea: &[u8], frame: &SceneFrame, (w, h): (u32, u32), tug: [f64; 3]) {
    // aft main deck of the tug, starboard of the centreline, away from the arrows
    let deck = project_to_pixel(&frame.camera, w, h, add(tug, [-6.0, 4.0, -1.45])).unwrap();
    let c = pixel(image, w, deck);
    assert!(diff(c, pixel(sea, w, deck)) > 40, "tug deck shows sea: {c:?}");
    // upper rows are sky, brighter than the sea at the bottom
    let sky = pixel(sea, w, [320.0, 5.0]);
    let water = pixel(sea, w, [320.0, 355.0]);
    assert!(sky.iter().sum::<i32>() > water.iter().sum::<i32>() + 150, "sky {sky:?} vs sea {water:?}");
    assert!(sky[2] > sky[0], "sky is blue: {sky:?}");
    // the tanker's accommodation block rises above the horizon line ahead
    let bridge = project_to_pixel(&frame.camera, w, h, add(TANKER_POS, [-140.0, 0.0, -20.0])).unwrap();
    assert!(diff(pixel(image, w, bridge), pixel(sea, w, bridge)) > 40, "tanker accommodation missing");
}

#[test]
fn night_is_dark_with_lights() {
    let _g = lock();
    let (w, h) = (320u32, 180u32);
    let Some(mut r) = headless(w, h) else { return };
    let cam = Camera::Orbit { target_ned_m: tug_position(), azimuth_rad: 200f64.to_radians(), elevation_rad: 0.25, distance_m: 90.0 };
    let day = escort_frame(cam, 0.5);
    let night = SceneFrame { lighting: Lighting::Night, ..day.clone() };
    let dusk = SceneFrame { lighting: Lighting::Dusk, ..day.clone() };
    let mean =
        |img: &[u8]| img.chunks(4).map(|p| u64::from(p[0]) + u64::from(p[1]) + u64::from(p[2])).sum::<u64>() / (img.len() as u64 / 4);
    let day_img = r.render_rgba(&day).unwrap();
    let night_img = r.render_rgba(&night).unwrap();
    let (d, n) = (mean(&day_img), mean(&night_img));
    let k = mean(&r.render_rgba(&dusk).unwrap());
    println!("mean brightness: day {d}, dusk {k}, night {n}");
    assert!(n * 4 < d, "night {n} not much darker than day {d}");
    assert!(k * 2 < d && k > n, "dusk {k} lies between night {n} and day {d}, well below day");
    // navigation lights: a few bright pixels stand out of the dark
    let bright = night_img.chunks(4).filter(|p| p.iter().take(3).any(|&c| c > 200)).count();
    assert!(bright > 3, "no navigation lights at night ({bright} bright pixels)");
}

#[test]
fn renders_are_deterministic() {
    let _g = lock();
    let Some(mut r) = headless(320, 240) else { return };
    let frame = escort_frame(Camera::Orbit { target_ned_m: TANKER_POS, azimuth_rad: 3.6, elevation_rad: 0.3, distance_m: 500.0 }, 0.6);
    let a = r.render_rgba(&frame).unwrap();
    let b = r.render_rgba(&frame).unwrap();
    assert!(a == b, "two renders on one device differ");
    let mut other = headless(320, 240).unwrap();
    let c = other.render_rgba(&frame).unwrap();
    assert!(a == c, "renders on two devices differ");
    // and the picture is not trivially uniform
    assert!(a.chunks(4).any(|p| p != &a[..4]));
}

#[test]
fn resize_changes_the_image_size() {
    let _g = lock();
    let Some(mut r) = headless(64, 48) else { return };
    let frame = escort_frame(top_down(TANKER_POS, 400.0), 0.2);
    assert_eq!(r.render_rgba(&frame).unwrap().len(), 64 * 48 * 4);
    r.resize(100, 30).unwrap();
    assert_eq!(r.render_rgba(&frame).unwrap().len(), 100 * 30 * 4);
    assert!(matches!(r.resize(0, 10), Err(RenderError::InvalidSize { .. })));
}

#[test]
fn bench_60_frames_1280x720() {
    let _g = lock();
    let Some(mut r) = headless(1280, 720) else { return };
    let tug = tug_position();
    let mut frame =
        escort_frame(Camera::Chase { target_ned_m: add(tug, [60.0, 0.0, 0.0]), heading_rad: 0.0, distance_m: 140.0, height_m: 35.0 }, 0.5);
    r.render(&frame).unwrap(); // warm-up: pipelines, buffers, hull meshes
    let start = Instant::now();
    for i in 0..60 {
        frame.time_s = 12.5 + f64::from(i) / 60.0;
        r.render(&frame).unwrap();
    }
    let s = start.elapsed().as_secs_f64();
    println!("1280x720 chase view on {}: 60 frames in {:.2} s = {:.1} fps", r.adapter_info().name, s, 60.0 / s);
}

#[test]
fn example_images() {
    let _g = lock();
    let (w, h) = (1280u32, 720u32);
    let Some(mut r) = headless(w, h) else { return };
    let tug = tug_position();
    let dir = out_dir();
    let views = [
        (
            "chase.png",
            Camera::Chase { target_ned_m: add(tug, [60.0, 0.0, 0.0]), heading_rad: 0.0, distance_m: 140.0, height_m: 35.0 },
            false,
        ),
        ("top_down.png", top_down([TANKER_POS[0] - 120.0, TANKER_POS[1], 0.0], 420.0), false),
        ("top_down_tug.png", Camera::TopDown { centre_ned_m: add(tug, [8.0, 0.0, 0.0]), span_m: 60.0, heading_up: Some(0.5) }, false),
        (
            "orbit_quarter.png",
            Camera::Orbit {
                target_ned_m: add(TANKER_POS, [-150.0, 0.0, 0.0]),
                azimuth_rad: 215f64.to_radians(),
                elevation_rad: 0.22,
                distance_m: 260.0,
            },
            false,
        ),
        (
            "tug_close.png",
            Camera::Orbit {
                target_ned_m: add(tug, [0.0, 0.0, -3.0]),
                azimuth_rad: 130f64.to_radians(),
                elevation_rad: 0.3,
                distance_m: 55.0,
            },
            false,
        ),
        (
            "tanker_bow.png",
            Camera::Orbit {
                target_ned_m: add(TANKER_POS, [120.0, 0.0, -10.0]),
                azimuth_rad: 35f64.to_radians(),
                elevation_rad: 0.12,
                distance_m: 170.0,
            },
            false,
        ),
        (
            "tug_fore.png",
            Camera::Orbit {
                target_ned_m: add(tug, [6.0, 0.0, -3.0]),
                azimuth_rad: 50f64.to_radians(),
                elevation_rad: 0.35,
                distance_m: 34.0,
            },
            false,
        ),
        (
            "wheelhouse.png",
            Camera::Wheelhouse { eye_ned_m: add(tug, [3.6, 0.0, -7.3]), look_at_ned_m: add(TANKER_POS, [-120.0, 0.0, -10.0]) },
            false,
        ),
        (
            "night_chase.png",
            Camera::Chase { target_ned_m: add(tug, [60.0, 0.0, 0.0]), heading_rad: 0.3, distance_m: 150.0, height_m: 30.0 },
            true,
        ),
    ];
    for (name, camera, night) in views {
        let mut frame = escort_frame(camera, 0.55);
        frame.lighting = if night { Lighting::Night } else { Lighting::Day };
        let rgba = r.render_rgba(&frame).unwrap();
        let path = dir.join(name);
        tugsim_render::write_png(&path, w, h, &rgba).unwrap();
        println!("wrote {}", path.display());
    }
}

/// The sea's own waves shade the water: seen from a tug's chase camera, a 1.5 m swell of 60 m
/// travelling north changes the water's shading well beyond the ripples' (the mean difference
/// from calm water over the lower half of the picture, where the sea is), and half a period
/// later the pattern has moved by as much.
#[test]
fn the_sea_shows_its_waves() {
    let _g = lock();
    let Some(mut r) = headless(320, 240) else { return };
    let camera = Camera::Chase { target_ned_m: [500.0, 300.0, -3.0], heading_rad: 0.3, distance_m: 75.0, height_m: 24.0 };
    let calm = SceneFrame { camera, lighting: Lighting::Day, time_s: 0.0, ..SceneFrame::default() };
    let k = std::f64::consts::TAU / 60.0;
    let swell = |phase_rad: f64| SceneFrame { sea: vec![SeaWave { k_ned: [k, 0.0], amplitude_m: 1.5, phase_rad }], ..calm.clone() };
    // Mean per-channel difference over the lower half (the sea in front of the eye).
    let lower = |a: &[u8], b: &[u8]| {
        let half = a.len() / 2;
        let n = (a.len() - half) as f64;
        a[half..].iter().zip(&b[half..]).map(|(x, y)| f64::from(x.abs_diff(*y))).sum::<f64>() / n
    };
    let (c, s0, s1) =
        (r.render_rgba(&calm).unwrap(), r.render_rgba(&swell(0.0)).unwrap(), r.render_rgba(&swell(std::f64::consts::PI)).unwrap());
    let later = r.render_rgba(&SceneFrame { time_s: 2.0, ..calm.clone() }).unwrap();
    let (ripples, waves, moved) = (lower(&c, &later), lower(&c, &s0), lower(&s0, &s1));
    tugsim_render::write_png(&out_dir().join("sea_swell.png"), 320, 240, &s0).unwrap();
    assert!(waves > 1.5 * ripples + 0.5, "the swell shades the sea: {waves:.2} against the ripples' own change {ripples:.2}");
    assert!(moved > 1.5 * ripples + 0.5, "half a period later the pattern has moved: {moved:.2} (ripples {ripples:.2})");
}
