package org.collisionsim.vehicle;

import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.collisionsim.api.InputException;

/**
 * Faults injected on a MAVLink link, each frame drawn on its own (both directions, seeded): lost, sent twice, held
 * back so that later frames overtake it, and a fixed delay plus a uniform jitter on top of the link's latency.
 *
 * @param lossP      probability that a frame is lost
 * @param duplicateP probability that a frame arrives twice
 * @param reorderP   probability that a frame is held back by {@link #reorderHold()}
 * @param after      the faults begin this long into the run (simulated time), e.g. a link that fails mid-test
 */
public record LinkFaults(double lossP, double duplicateP, double reorderP, Duration delay, Duration jitter,
                         Duration after) {

    public static final LinkFaults NONE = new LinkFaults(0, 0, 0, Duration.ZERO, Duration.ZERO, Duration.ZERO);
    private static final Duration MIN_REORDER_HOLD = Duration.ofMillis(20);

    public LinkFaults {
        if (!(lossP >= 0 && lossP <= 1 && duplicateP >= 0 && duplicateP <= 1 && reorderP >= 0 && reorderP <= 1)) {
            throw new IllegalArgumentException("probabilities must be in [0, 1]");
        }
        if (delay.isNegative() || jitter.isNegative() || after.isNegative()) {
            throw new IllegalArgumentException("delay, jitter and after must not be negative");
        }
    }

    public boolean none() {
        return equals(NONE);
    }

    /** How long a reordered frame is held back: enough for the next frames to overtake it. */
    public Duration reorderHold() {
        Duration twice = delay.plus(jitter).multipliedBy(2);
        return twice.compareTo(MIN_REORDER_HOLD) > 0 ? twice : MIN_REORDER_HOLD;
    }

    /** {@code loss=P,dup=P,reorder=P,delay=MS,jitter=MS,after=S}, any subset, in any order. */
    public static LinkFaults parse(String option, String spec) throws InputException {
        Map<String, Double> v = new LinkedHashMap<>(Map.of("loss", 0.0, "dup", 0.0, "reorder", 0.0, "delay", 0.0,
                "jitter", 0.0, "after", 0.0));
        for (String part : spec.split(",")) {
            String[] kv = part.strip().split("=", 2);
            String key = kv[0].strip().toLowerCase(Locale.ROOT);
            if (kv.length != 2 || !v.containsKey(key)) {
                throw new InputException(option + ": expected loss=P,dup=P,reorder=P,delay=MS,jitter=MS,after=S, got '"
                        + part.strip() + "'");
            }
            double x;
            try {
                x = Double.parseDouble(kv[1].strip());
            } catch (NumberFormatException e) {
                throw new InputException(option + ": " + key + " is not a number: '" + kv[1].strip() + "'");
            }
            double max = switch (key) {
                case "delay", "jitter" -> 60_000;
                case "after" -> 86_400;
                default -> 1;
            };
            if (!(x >= 0) || x > max) {
                String unit = key.equals("after") ? " s" : max == 1 ? "" : " ms";
                throw new InputException(option + ": " + key + " must be in [0, " + (max == 1 ? "1" : (long) max + unit)
                        + "], got " + kv[1].strip());
            }
            v.put(key, x);
        }
        return new LinkFaults(v.get("loss"), v.get("dup"), v.get("reorder"),
                Duration.ofNanos(Math.round(v.get("delay") * 1e6)), Duration.ofNanos(Math.round(v.get("jitter") * 1e6)),
                Duration.ofNanos(Math.round(v.get("after") * 1e9)));
    }

    /** The notation {@link #parse} reads. */
    public String spec() {
        return String.format(Locale.ROOT, "loss=%s,dup=%s,reorder=%s,delay=%s,jitter=%s,after=%s", lossP, duplicateP,
                reorderP, delay.toNanos() / 1e6, jitter.toNanos() / 1e6, after.toNanos() / 1e9);
    }
}
