//! Times as the user reads them ("2026-12-13 15:30:12 UTC, 4 minutes ago") and as file names
//! that sort in time order. UTC, because the standard library knows no time zones and a
//! dependency for the offer's one line is not worth it; "minutes ago" carries the meaning.

use std::time::{SystemTime, UNIX_EPOCH};

/// Seconds since 1970 (negative before) and the milliseconds within that second.
fn unix(t: SystemTime) -> (i64, u32) {
    match t.duration_since(UNIX_EPOCH) {
        Ok(d) => (d.as_secs() as i64, d.subsec_millis()),
        Err(e) => {
            // Before 1970: count down, so the second and millisecond are still in range.
            let d = e.duration();
            let mut secs = -(d.as_secs() as i64);
            let mut millis = d.subsec_millis();
            if millis > 0 {
                secs -= 1;
                millis = 1000 - millis;
            }
            (secs, millis)
        }
    }
}

/// (year, month, day, hour, minute, second) in UTC. The date part is Howard Hinnant's
/// `civil_from_days`, exact over the whole proleptic Gregorian calendar.
fn civil(secs: i64) -> (i64, u32, u32, u32, u32, u32) {
    let days = secs.div_euclid(86_400);
    let in_day = secs.rem_euclid(86_400) as u32;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let month = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let year = yoe + era * 400 + i64::from(month <= 2);
    (
        year,
        month,
        day,
        in_day / 3600,
        in_day / 60 % 60,
        in_day % 60,
    )
}

/// "2026-12-13 15:30:12 UTC".
pub fn utc(t: SystemTime) -> String {
    let (y, mo, d, h, mi, s) = civil(unix(t).0);
    format!("{y:04}-{mo:02}-{d:02} {h:02}:{mi:02}:{s:02} UTC")
}

/// "20261213-153012.345": for names of files kept aside; sorts by time, to the millisecond.
pub fn for_file_name(t: SystemTime) -> String {
    let (secs, millis) = unix(t);
    let (y, mo, d, h, mi, s) = civil(secs);
    format!("{y:04}{mo:02}{d:02}-{h:02}{mi:02}{s:02}.{millis:03}")
}

/// "4 minutes ago", from `t` to `now`.
pub fn ago(t: SystemTime, now: SystemTime) -> String {
    let Ok(elapsed) = now.duration_since(t) else {
        return "later than this machine's clock says it is now".into();
    };
    let secs = elapsed.as_secs();
    let (n, unit) = match secs {
        0..10 => return "just now".into(),
        10..120 => (secs, "second"),
        120..7_200 => (secs / 60, "minute"),
        7_200..172_800 => (secs / 3600, "hour"),
        _ => (secs / 86_400, "day"),
    };
    format!("{n} {unit}s ago")
}

#[cfg(test)]
mod tests {
    use std::time::Duration;

    use super::*;

    fn at(secs: i64) -> SystemTime {
        if secs >= 0 {
            UNIX_EPOCH + Duration::from_secs(secs as u64)
        } else {
            UNIX_EPOCH - Duration::from_secs(secs.unsigned_abs())
        }
    }

    /// Expected values from `date -u -d @SECONDS`.
    #[test]
    fn dates_match_the_system_date_command() {
        assert_eq!(utc(at(0)), "1970-01-01 00:00:00 UTC");
        assert_eq!(utc(at(1_767_323_045)), "2026-01-02 03:04:05 UTC");
        assert_eq!(utc(at(1_797_175_812)), "2026-12-13 15:30:12 UTC");
        assert_eq!(utc(at(951_868_799)), "2000-02-29 23:59:59 UTC");
        assert_eq!(utc(at(-1)), "1969-12-31 23:59:59 UTC");
        let t = at(1_797_175_812) + Duration::from_millis(45);
        assert_eq!(for_file_name(t), "20261213-153012.045");
    }

    #[test]
    fn file_names_sort_in_time_order() {
        let base = at(1_797_175_812);
        let names: Vec<String> = [0, 1, 999, 1000, 61_000, 86_400_000]
            .iter()
            .map(|&ms| for_file_name(base + Duration::from_millis(ms)))
            .collect();
        let mut sorted = names.clone();
        sorted.sort();
        assert_eq!(sorted, names);
    }

    #[test]
    fn ages_read_as_a_person_says_them() {
        let now = at(1_000_000);
        assert_eq!(ago(at(1_000_000 - 3), now), "just now");
        assert_eq!(ago(at(1_000_000 - 45), now), "45 seconds ago");
        assert_eq!(ago(at(1_000_000 - 4 * 60 - 5), now), "4 minutes ago");
        assert_eq!(ago(at(1_000_000 - 3 * 3600), now), "3 hours ago");
        assert_eq!(ago(at(1_000_000 - 5 * 86_400), now), "5 days ago");
        assert!(ago(at(1_000_100), now).contains("clock"));
    }
}
