package org.collisionsim.link;

/**
 * How long receptions took from send to arrival, over a run: mean, median, 90th and 99th percentiles and maximum,
 * in milliseconds. Percentiles have 10 µs resolution ({@link DeliveryTally}). A per-beacon link model delivers at
 * the instant of sending, so all are 0 there; {@link #NONE} when nothing was received.
 */
public record Latency(double meanMs, double p50Ms, double p90Ms, double p99Ms, double maxMs) {

    public static final Latency NONE = new Latency(Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN);
}
