//! The scene epoch: an ISO 8601 UTC instant (`2022-03-20T15:33:00Z`) and
//! the times the environment models read from it. UT1 and TT are taken as
//! UTC: |UT1 - UTC| < 0.9 s turns the Earth by < 0.004 deg, and TT - UTC
//! (69 s in 2022) moves the Sun by < 0.001 deg, both below the models'
//! own accuracy.

/// Seconds per day.
const DAY_S: f64 = 86_400.0;
/// Days from 1970-01-01T00:00 to J2000.0 (2000-01-01T12:00).
const J2000_FROM_UNIX_DAYS: f64 = 10_957.5;

/// A UTC instant, as days since J2000.0 split in a whole and a fraction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Epoch {
    /// Whole days since 1970-01-01 (the civil day of the instant).
    unix_day: i64,
    /// Seconds into that day \[s\].
    second_of_day_s: f64,
}

/// Days from 1970-01-01 to the civil date `y-m-d` (proleptic Gregorian;
/// H. Hinnant's `days_from_civil`).
fn days_from_civil(y: i64, m: i64, d: i64) -> i64 {
    let y = if m <= 2 { y - 1 } else { y };
    let era = y.div_euclid(400);
    let yoe = y - era * 400;
    let doy = (153 * (m + if m > 2 { -3 } else { 9 }) + 2) / 5 + d - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    era * 146_097 + doe - 719_468
}

fn is_leap(y: i64) -> bool {
    (y % 4 == 0 && y % 100 != 0) || y % 400 == 0
}

impl Epoch {
    /// Parse `YYYY-MM-DDTHH:MM:SS[.fff]Z` (UTC only); the error says what
    /// part is wrong.
    pub fn parse(text: &str) -> Result<Epoch, String> {
        let bad = |why: &str| format!("\"{text}\": {why} (expected UTC like 2022-03-20T15:33:00Z)");
        let body = text.strip_suffix('Z').ok_or_else(|| bad("must end in Z"))?;
        let (date, time) = body
            .split_once('T')
            .ok_or_else(|| bad("no T between date and time"))?;
        let num = |s: &str, what: &str| -> Result<i64, String> {
            if s.is_empty() || !s.bytes().all(|b| b.is_ascii_digit()) {
                return Err(bad(&format!("{what} `{s}` is not a number")));
            }
            s.parse()
                .map_err(|_| bad(&format!("{what} `{s}` is out of range")))
        };
        let d: Vec<&str> = date.split('-').collect();
        let t: Vec<&str> = time.split(':').collect();
        let ([y, mo, da], [h, mi, s]) = (d.as_slice(), t.as_slice()) else {
            return Err(bad("date or time has the wrong number of fields"));
        };
        let (y, mo, da) = (num(y, "year")?, num(mo, "month")?, num(da, "day")?);
        let (h, mi) = (num(h, "hour")?, num(mi, "minute")?);
        let (whole, frac) = s.split_once('.').unwrap_or((s, "0"));
        num(whole, "second")?;
        num(frac, "second fraction")?;
        let sec: f64 = s
            .parse()
            .map_err(|_| bad(&format!("second `{s}` is not a number")))?;
        let month_days = [
            31,
            if is_leap(y) { 29 } else { 28 },
            31,
            30,
            31,
            30,
            31,
            31,
            30,
            31,
            30,
            31,
        ];
        if !(1..=12).contains(&mo) || da < 1 || da > month_days[(mo - 1) as usize] {
            return Err(bad("no such date"));
        }
        if h > 23 || mi > 59 || sec >= 60.0 {
            return Err(bad("no such time of day"));
        }
        Ok(Epoch {
            unix_day: days_from_civil(y, mo, da),
            second_of_day_s: 3600.0 * h as f64 + 60.0 * mi as f64 + sec,
        })
    }

    /// Days since J2000.0 at `t_s` seconds after the epoch.
    pub fn days_since_j2000(&self, t_s: f64) -> f64 {
        (self.unix_day as f64 - J2000_FROM_UNIX_DAYS) + (self.second_of_day_s + t_s) / DAY_S
    }

    /// Day of the year (1 = January 1st) and seconds of that day \[s\] at
    /// `t_s` seconds after the epoch.
    pub fn day_of_year_and_seconds(&self, t_s: f64) -> (i32, f64) {
        let s = self.second_of_day_s + t_s;
        let day = self.unix_day + s.div_euclid(DAY_S) as i64;
        let sec = s.rem_euclid(DAY_S);
        // the civil year of `day`: its January 1st is the last one not
        // after it (the first guess is near; it may be off either way)
        let mut y = 1970 + day.div_euclid(366);
        while days_from_civil(y, 1, 1) > day {
            y -= 1;
        }
        while days_from_civil(y + 1, 1, 1) <= day {
            y += 1;
        }
        ((day - days_from_civil(y, 1, 1) + 1) as i32, sec)
    }

    /// Earth rotation angle \[rad\] at `t_s` (IERS 2010, eq. 5.15):
    /// 2 pi (0.7790572732640 + 1.00273781191135448 D), D days since J2000.0.
    pub fn earth_rotation_angle(&self, t_s: f64) -> f64 {
        let d = self.days_since_j2000(t_s);
        let turns = 0.779_057_273_264_0 + 0.002_737_811_911_354_48 * d + d.rem_euclid(1.0);
        std::f64::consts::TAU * turns.rem_euclid(1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn j2000_and_known_julian_dates() {
        // J2000.0 is 2000-01-01T12:00 (JD 2451545.0)
        let e = Epoch::parse("2000-01-01T12:00:00Z").unwrap();
        assert_eq!(e.days_since_j2000(0.0), 0.0);
        // JD 2459658.5 is 2022-03-20T00:00 (USNO)
        let e = Epoch::parse("2022-03-20T00:00:00Z").unwrap();
        assert_eq!(e.days_since_j2000(0.0), 2459658.5 - 2451545.0);
        assert_eq!(e.days_since_j2000(43_200.0), 2459659.0 - 2451545.0);
        assert_eq!(e.day_of_year_and_seconds(0.0), (79, 0.0));
        // a leap year's December 31st, and the next day after midnight
        let e = Epoch::parse("2024-12-31T23:00:00.5Z").unwrap();
        assert_eq!(e.day_of_year_and_seconds(0.0), (366, 82_800.5));
        assert_eq!(e.day_of_year_and_seconds(3_600.0), (1, 0.5));
        // before 1970 too: a leap year's last day, a plain March 1st, a
        // century that is not a leap year
        for (utc, day) in [
            ("1968-12-31T00:00:00Z", 366),
            ("1969-01-01T00:00:00Z", 1),
            ("1950-03-01T00:00:00Z", 60),
            ("1900-12-31T00:00:00Z", 365),
        ] {
            assert_eq!(
                Epoch::parse(utc).unwrap().day_of_year_and_seconds(0.0).0,
                day,
                "{utc}"
            );
        }
    }

    #[test]
    fn the_rotation_angle_matches_sofa_s_test_value() {
        // SOFA's t_sofa_c: iauEra00(2400000.5, 54388.0) = 0.4022837240028158102
        // rad, MJD 54388 = 2007-10-15T00:00 (UT1 taken as UTC)
        let e = Epoch::parse("2007-10-15T00:00:00Z").unwrap();
        let era = e
            .earth_rotation_angle(0.0)
            .rem_euclid(std::f64::consts::TAU);
        assert!((era - 0.402_283_724_002_815_8).abs() < 1e-11, "{era}");
    }

    #[test]
    fn the_earth_turns_once_a_sidereal_day_from_its_j2000_angle() {
        let e = Epoch::parse("2000-01-01T12:00:00Z").unwrap();
        let tau = std::f64::consts::TAU;
        assert!((e.earth_rotation_angle(0.0) - 0.779_057_273_264 * tau).abs() < 1e-12);
        // 1.00273781191135448 turns per day: back to the start after 86164.0905 s
        let sidereal = 86_400.0 / 1.002_737_811_911_354_5;
        let back = e.earth_rotation_angle(sidereal) - e.earth_rotation_angle(0.0);
        assert!(back.abs() < 1e-9, "{back}");
    }

    #[test]
    fn malformed_epochs_say_what_is_wrong() {
        for (text, why) in [
            ("2022-03-20T15:33:00", "must end in Z"),
            ("2022-03-20 15:33:00Z", "no T"),
            ("2022-02-30T00:00:00Z", "no such date"),
            ("2022-03-20T24:00:00Z", "no such time"),
            ("2022-3x-20T00:00:00Z", "month `3x`"),
            ("2022-03-20T00:00Z", "wrong number of fields"),
        ] {
            let e = Epoch::parse(text).unwrap_err();
            assert!(e.contains(why) && e.contains(text), "{text}: {e}");
        }
    }
}
