package org.collisionsim.protocol.thesis;

import org.collisionsim.api.InputException;
import org.collisionsim.api.TextFiles;
import org.collisionsim.api.Parameter;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Arrays;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.Function;
import java.util.regex.Pattern;

/**
 * Reads {@code config/protocol.properties}-style files ({@code key = value}, {@code #} or {@code !} comments)
 * into a {@link ProtocolConfig}. Keys not in the file keep their SPEC §8 defaults; an unknown key, a repeated
 * key, an empty, non-numeric or out-of-range value is an {@link InputException} naming file, line and key.
 */
public final class ProtocolConfigLoader {

    private enum Kind { WHOLE, MILLIS, REAL }

    /** Longest time any parameter may be: longer is a typo, and would overflow nanosecond arithmetic. */
    private static final long DAY_MS = 86_400_000L;
    /** Largest distance any parameter may be (m): far beyond any WiFi range. */
    private static final double MAX_M = 100_000;

    /**
     * One configurable parameter: its key, how it is read, its range and its value in a config. The range is
     * {@code [min, max]}, or {@code (min, max]} when {@code minExcluded} (a distance of 0 would disable a check).
     */
    private record Key(String name, Kind kind, double min, boolean minExcluded, double max,
                       Function<ProtocolConfig, Object> get) {

        boolean inRange(double v) {
            return (minExcluded ? v > min : v >= min) && v <= max;
        }

        String range() {
            return (minExcluded ? "(" : "[") + number(min) + ", " + number(max) + "]";
        }

        private static String number(double v) {
            return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
        }
    }

    private static Key whole(String name, long min, long max, Function<ProtocolConfig, Object> get) {
        return new Key(name, Kind.WHOLE, min, false, max, get);
    }

    private static Key millis(String name, long min, Function<ProtocolConfig, Object> get) {
        return new Key(name, Kind.MILLIS, min, false, DAY_MS, get);
    }

    /** A distance that must be positive: 0 would turn its check off without a word. */
    private static Key metres(String name, Function<ProtocolConfig, Object> get) {
        return new Key(name, Kind.REAL, 0, true, MAX_M, get);
    }

    /**
     * The validation table: every key with its range. A period or a time compared against must be at least 1 ms
     * (0 disables the timed risk check, or would spin a scheduler); waits may be 0 (act at once).
     */
    private static final List<Key> KEYS = List.of(
            millis("beacon.periodMs", 1, ProtocolConfig::beaconPeriod),
            millis("beacon.jitterMs", 0, ProtocolConfig::beaconJitter),
            whole("beacon.perRenewal", 1, 1000, ProtocolConfig::beaconsPerRenewal),
            millis("beacon.expirationMs", 1, ProtocolConfig::beaconExpiration),
            millis("beacon.horizonMs", 0, ProtocolConfig::beaconHorizon),
            millis("beacon.hopMs", 1, ProtocolConfig::hop),
            new Key("beacon.minSpeedMps", Kind.REAL, 0, false, 1000, ProtocolConfig::minSpeedToPredictMps),
            whole("beacon.maxPoints", 1, Beacon.MAX_POINTS, ProtocolConfig::maxPoints),
            millis("collision.checkPeriodMs", 1, ProtocolConfig::collisionCheckPeriod),
            metres("collision.distanceM", ProtocolConfig::collisionDistanceM),
            metres("collision.altitudeM", ProtocolConfig::collisionAltitudeM),
            metres("risk.distanceM", ProtocolConfig::riskDistanceM),
            metres("risk.altitudeM", ProtocolConfig::riskAltitudeM),
            millis("risk.timeMs", 1, ProtocolConfig::riskTime),
            metres("risk.maxDistanceM", ProtocolConfig::maxDistanceToRiskM),
            millis("risk.checkPeriodMs", 1, ProtocolConfig::riskCheckPeriod),
            metres("safe.distanceM", ProtocolConfig::safeDistanceM),
            millis("standStill.waitMs", 0, ProtocolConfig::standStillWait),
            millis("overtake.checkMs", 0, ProtocolConfig::overtakeCheck),
            millis("relisten.afterSolvingMs", 0, ProtocolConfig::relistenAfterSolving),
            millis("deadlock.timeoutMs", 1, ProtocolConfig::deadlockTimeout));

    /** An IPv4 literal: checked before the JDK parses it, so a host name never triggers a DNS lookup. */
    private static final Pattern IPV4 = Pattern.compile("\\d{1,3}(\\.\\d{1,3}){3}");

    private ProtocolConfigLoader() {
    }

    /** Every parameter of {@code config} under its file key, in file order, so results can record them. */
    public static Map<String, String> toProperties(ProtocolConfig config) {
        Map<String, String> out = new LinkedHashMap<>();
        for (Key k : KEYS) {
            Object v = k.get().apply(config);
            out.put(k.name(), v instanceof Duration d ? Long.toString(d.toMillis()) : String.valueOf(v));
        }
        return out;
    }

    public static ProtocolConfig load(Path file) throws InputException {
        List<String> lines = TextFiles.readLines(file);
        Map<String, Object> values = new HashMap<>();
        Map<String, Integer> seenAt = new HashMap<>();
        for (int i = 0; i < lines.size(); i++) {
            int lineNo = i + 1;
            String line = lines.get(i).strip();
            if (line.isEmpty() || line.startsWith("#") || line.startsWith("!")) {
                continue;
            }
            int sep = separator(line);
            if (sep < 0) {
                throw new InputException(file, lineNo, "expected key = value, got '" + line + "'");
            }
            String name = line.substring(0, sep).strip();
            String raw = line.substring(sep + 1).strip();
            Key key = KEYS.stream().filter(k -> k.name().equals(name)).findFirst()
                    .orElseThrow(() -> new InputException(file, lineNo, "unknown key '" + name + "'"));
            Integer before = seenAt.putIfAbsent(name, lineNo);
            if (before != null) {
                throw new InputException(file, lineNo, name + ": already set on line " + before);
            }
            values.put(name, parse(key, raw, file, lineNo));
        }
        for (Key k : KEYS) {
            values.computeIfAbsent(k.name(), n -> k.get().apply(ProtocolConfig.defaults()));
        }
        return build(values);
    }

    private static int separator(String line) {
        int eq = line.indexOf('=');
        int colon = line.indexOf(':');
        if (eq < 0) {
            return colon;
        }
        return colon < 0 ? eq : Math.min(eq, colon);
    }

    private static Object parse(Key key, String raw, Path file, int line) throws InputException {
        if (raw.isEmpty()) {
            throw new InputException(file, line, key.name() + ": missing value");
        }
        double v;
        try {
            v = key.kind() == Kind.REAL ? Double.parseDouble(raw) : Long.parseLong(raw);
        } catch (NumberFormatException e) {
            throw new InputException(file, line, key.name() + ": not a " + (key.kind() == Kind.REAL ? "" : "whole ")
                    + "number: '" + raw + "'");
        }
        if (!key.inRange(v)) {
            throw new InputException(file, line, key.name() + ": must be in " + key.range() + ", got " + raw);
        }
        return switch (key.kind()) {
            case MILLIS -> Duration.ofMillis((long) v);
            case WHOLE -> (int) v;
            default -> v;
        };
    }

    private static ProtocolConfig build(Map<String, Object> v) {
        return new ProtocolConfig(
                (Duration) v.get("beacon.periodMs"),
                (Duration) v.get("beacon.jitterMs"),
                (Integer) v.get("beacon.perRenewal"),
                (Duration) v.get("beacon.expirationMs"),
                (Duration) v.get("beacon.horizonMs"),
                (Duration) v.get("beacon.hopMs"),
                (Double) v.get("beacon.minSpeedMps"),
                (Integer) v.get("beacon.maxPoints"),
                (Duration) v.get("collision.checkPeriodMs"),
                (Double) v.get("collision.distanceM"),
                (Double) v.get("collision.altitudeM"),
                (Double) v.get("risk.distanceM"),
                (Double) v.get("risk.altitudeM"),
                (Duration) v.get("risk.timeMs"),
                (Double) v.get("risk.maxDistanceM"),
                (Duration) v.get("risk.checkPeriodMs"),
                (Double) v.get("safe.distanceM"),
                (Duration) v.get("standStill.waitMs"),
                (Duration) v.get("overtake.checkMs"),
                (Duration) v.get("relisten.afterSolvingMs"),
                (Duration) v.get("deadlock.timeoutMs"));
    }

    /** Every key as a {@link Parameter} with its default and range, described by {@code descriptions} (by key). */
    public static List<Parameter> parameters(Map<String, String> descriptions) {
        Map<String, String> defaults = toProperties(ProtocolConfig.defaults());
        List<Parameter> out = new ArrayList<>();
        for (Key k : KEYS) {
            String d = descriptions.getOrDefault(k.name(), "");
            String v = defaults.get(k.name());
            out.add(switch (k.kind()) {
                case REAL -> Parameter.number(k.name(), Parameter.Type.DECIMAL,
                        k.name().endsWith("Mps") ? "m/s" : "m", v, k.min(), k.max(), d);
                case MILLIS -> Parameter.number(k.name(), Parameter.Type.MILLIS, "ms", v, k.min(), k.max(), d);
                case WHOLE -> Parameter.number(k.name(), Parameter.Type.INTEGER, "", v, k.min(), k.max(), d);
            });
        }
        return out;
    }

    /**
     * A config from values as a file writes them, by key (those {@link #parameters} checked); the keys not given
     * keep their SPEC §8 defaults. For protocols built on this one with keys of their own (MBCAP).
     */
    public static ProtocolConfig fromProperties(Map<String, String> properties) throws InputException {
        Map<String, Object> values = new HashMap<>();
        for (Key k : KEYS) {
            String raw = properties.get(k.name());
            values.put(k.name(), raw == null ? k.get().apply(ProtocolConfig.defaults()) : parse(k, raw, null, 0));
        }
        return build(values);
    }
}
