//! Proleptic Gregorian dates as day numbers since 1970-01-01, after H. Hinnant,
//! "chrono-compatible low-level date algorithms" (2013): the one date arithmetic of the
//! program (hindcast time stamps, the report's date).

/// Days in month `m` (1–12) of year `y`.
pub fn days_in_month(y: i64, m: i64) -> i64 {
    match m {
        1 | 3 | 5 | 7 | 8 | 10 | 12 => 31,
        4 | 6 | 9 | 11 => 30,
        _ if (y % 4 == 0 && y % 100 != 0) || y % 400 == 0 => 29,
        _ => 28,
    }
}

/// Days since 1970-01-01 of the date `y`-`m`-`d` (Hinnant's `days_from_civil`).
///
/// # Examples
///
/// ```
/// use stickslip::domain::calendar::days_from_civil;
/// assert_eq!(days_from_civil(1970, 1, 1), 0);
/// // 30 years of 365 days and the 7 leap days of 1972–1996, plus January and February 2000
/// assert_eq!(days_from_civil(2000, 3, 1), 30 * 365 + 7 + 31 + 29);
/// ```
pub fn days_from_civil(y: i64, m: i64, d: i64) -> i64 {
    let y = if m <= 2 { y - 1 } else { y };
    let era = y.div_euclid(400);
    let yoe = y - era * 400;
    let mp = (m + 9) % 12;
    let doy = (153 * mp + 2) / 5 + d - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    era * 146_097 + doe - 719_468
}

/// The date (year, month 1–12, day 1–31) of day number `z` since 1970-01-01: the inverse
/// of [`days_from_civil`] (Hinnant's `civil_from_days`).
///
/// # Examples
///
/// ```
/// use stickslip::domain::calendar::civil_from_days;
/// assert_eq!(civil_from_days(0), (1970, 1, 1));
/// assert_eq!(civil_from_days(11_017), (2000, 3, 1));
/// ```
pub fn civil_from_days(z: i64) -> (i64, i64, i64) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_centuries_round_trip_at_every_month_start_and_end() {
        for y in [1600, 1899, 1900, 1999, 2000, 2024, 2100] {
            for m in 1..=12 {
                let d = days_from_civil(y, m, 1);
                assert_eq!(civil_from_days(d), (y, m, 1));
                assert_eq!(
                    civil_from_days(d + days_in_month(y, m) - 1),
                    (y, m, days_in_month(y, m))
                );
            }
        }
        assert_eq!(days_in_month(1900, 2), 28);
        assert_eq!(days_in_month(2000, 2), 29);
    }
}
