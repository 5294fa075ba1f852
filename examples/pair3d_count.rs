fn main() {
    let unit = blkmesh::blocking::hex::CORNER_STU
        .map(|c| glam::DVec3::new(c[0] as f64, c[1] as f64, c[2] as f64));
    for k in [90u32, 95, 100, 105] {
        let p = blkmesh::template::hex::Pair3d::from_numbers(&[k, k, k, k, k, k, k / 3]).unwrap();
        println!(
            "{k}: {} hexes, N = {:?}",
            p.blocking(unit, None).elements(),
            p.external()
        );
    }
}
