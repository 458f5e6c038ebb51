//! Times as the user reads them, in their own time zone ("2026-12-13 16:30:12 CET, 4 minutes
//! ago"), and as file names that sort in time order. The calendar and the zones are `jiff`'s:
//! the system's zone is `TZ`, else `/etc/localtime` (UTC where neither says).

use std::time::{SystemTime, UNIX_EPOCH};

use jiff::Timestamp;
use jiff::fmt::strtime;
use jiff::tz::TimeZone;

/// `t` as a `jiff` timestamp; a clock outside its years −9999 … 9999 reads as the nearest end.
fn timestamp(t: SystemTime) -> Timestamp {
    Timestamp::try_from(t).unwrap_or(if t < UNIX_EPOCH {
        Timestamp::MIN
    } else {
        Timestamp::MAX
    })
}

/// "2026-12-13 16:30:12 CET": `t` in the user's time zone, named by its abbreviation.
pub fn local(t: SystemTime) -> String {
    in_zone(t, &TimeZone::system())
}

/// [`local`] in a given zone (the tests name one, so they do not depend on the machine's).
pub fn in_zone(t: SystemTime, zone: &TimeZone) -> String {
    let zoned = timestamp(t).to_zoned_datetime(zone.clone());
    strtime::format("%Y-%m-%d %H:%M:%S %Z", &zoned).unwrap_or_else(|_| zoned.to_string())
}

/// "20261213-153012.345": for names of files kept aside; sorts by time, to the millisecond.
/// In UTC, not the user's zone: a name written after a change of zone, or the hour daylight
/// saving time repeats, must still sort after the ones before it.
pub fn for_file_name(t: SystemTime) -> String {
    let utc = timestamp(t).to_zoned_datetime(TimeZone::UTC);
    strtime::format("%Y%m%d-%H%M%S.%3f", &utc).unwrap_or_else(|_| utc.to_string())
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

    /// Central European time, by its POSIX rule (no time zone database needed).
    fn berlin() -> TimeZone {
        TimeZone::posix("CET-1CEST,M3.5.0,M10.5.0/3").expect("a valid rule")
    }

    /// Expected values from `TZ=Europe/Berlin date -d @SECONDS` and `date -u -d @SECONDS`.
    #[test]
    fn times_read_in_the_zone_they_are_shown_in() {
        assert_eq!(
            in_zone(at(1_797_175_812), &berlin()),
            "2026-12-13 16:30:12 CET"
        );
        // Summer time, and the day after in Berlin while it is still the day before in UTC.
        assert_eq!(
            in_zone(at(1_782_943_200), &berlin()),
            "2026-07-02 00:00:00 CEST"
        );
        assert_eq!(
            in_zone(at(1_782_943_200), &TimeZone::UTC),
            "2026-07-01 22:00:00 UTC"
        );
        assert_eq!(in_zone(at(0), &TimeZone::UTC), "1970-01-01 00:00:00 UTC");
        assert_eq!(
            in_zone(at(951_868_799), &TimeZone::UTC),
            "2000-02-29 23:59:59 UTC"
        );
        assert_eq!(in_zone(at(-1), &TimeZone::UTC), "1969-12-31 23:59:59 UTC");
    }

    #[test]
    fn file_names_are_utc_whatever_the_zone() {
        let t = at(1_797_175_812) + Duration::from_millis(45);
        assert_eq!(for_file_name(t), "20261213-153012.045");
        assert_eq!(for_file_name(at(-1)), "19691231-235959.000");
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
