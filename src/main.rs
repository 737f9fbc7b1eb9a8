fn main() {
    let s = stickslip::input::load(stickslip::input::Source::Default, &[]).unwrap();
    let r = stickslip::mechanics::analyse(&s).unwrap();
    println!("{}", serde_json::to_string_pretty(&r).unwrap());
}
