package org.collisionsim.report;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Optional;
import java.util.TreeSet;
import org.apache.commons.math3.distribution.TDistribution;
import org.apache.commons.math3.stat.descriptive.SummaryStatistics;
import org.apache.commons.math3.stat.interval.WilsonScoreInterval;

/**
 * A Monte-Carlo battery's figures for one scenario, over its seeds: per drone the Δt (flight time with avoidance
 * minus without, same seed) with its mean, standard deviation, range and 95 % confidence interval of the mean
 * (Student's t); the collision rates with and without avoidance with their 95 % Wilson intervals; emergency
 * landings; and for each the worst seed, so that it can be flown again alone with {@code run ... --seed}.
 */
public final class BatteryStatistics {

    /** Confidence level of every interval. */
    public static final double CONFIDENCE = 0.95;

    /** One seed's pair of runs; a run not (yet) done is null. */
    public record SeedPair(long seed, RunResult withAvoidance, RunResult withoutAvoidance) {

        /**
         * Both runs completed, so their flight times compare; one completed-with-failure is not: a drone flew part of
         * it without its protocol.
         */
        boolean comparable() {
            return withAvoidance != null && withoutAvoidance != null && withAvoidance.outcome().equals("completed")
                    && withoutAvoidance.outcome().equals("completed");
        }
    }

    /** Δt of one drone. NaN figures where there are too few pairs (no pair; the interval needs two). */
    public record Delta(int droneId, int pairs, double meanS, double sdS, double minS, double maxS, double ciLowS,
                        double ciHighS, Long worstSeed, int emergencyLandings, int withRuns, Long emergencySeed) {
    }

    /** How many of the runs had an event, the rate and its Wilson interval; the worst seed, or null. */
    public record Rate(int events, int runs, double rate, double low, double high, Long worstSeed) {

        static Rate of(int events, int runs, Long worstSeed) {
            if (runs == 0) {
                return new Rate(0, 0, Double.NaN, Double.NaN, Double.NaN, worstSeed);
            }
            var ci = new WilsonScoreInterval().createInterval(runs, events, CONFIDENCE);
            return new Rate(events, runs, events / (double) runs, ci.getLowerBound(), ci.getUpperBound(), worstSeed);
        }
    }

    /**
     * @param collisionsWith    runs with avoidance that collided; worst seed: the smallest separation
     * @param collisionsWithout runs without avoidance that collided; worst seed: the smallest separation
     * @param aborted           runs (either kind) that were aborted; worst seed: the first one
     * @param separationsWith   smallest separations with avoidance over the seeds, each way
     * @param protocolFailures  runs with avoidance whose protocol failed on a drone; worst seed: the first one
     */
    public record Scenario(String name, int seeds, List<Delta> drones, Rate collisionsWith, Rate collisionsWithout,
                           Rate aborted, Separations separationsWith, Rate protocolFailures) {
    }

    private BatteryStatistics() {
    }

    public static Scenario of(String name, List<SeedPair> pairs) {
        List<RunResult> with = pairs.stream().map(SeedPair::withAvoidance).filter(r -> r != null).toList();
        List<RunResult> without = pairs.stream().map(SeedPair::withoutAvoidance).filter(r -> r != null).toList();
        TreeSet<Integer> ids = new TreeSet<>();
        with.forEach(r -> r.drones().forEach(d -> ids.add(d.id())));
        List<Delta> drones = new ArrayList<>();
        for (int id : ids) {
            drones.add(delta(id, pairs, with));
        }
        List<RunResult> all = new ArrayList<>(with);
        all.addAll(without);
        List<RunResult> aborted = all.stream().filter(r -> r.outcome().equals("aborted")).toList();
        List<RunResult> failed = with.stream().filter(r -> !r.protocolFailedDrones().isEmpty()).toList();
        return new Scenario(name, pairs.size(), drones, collisions(with), collisions(without), firstOf(aborted, all),
                with.stream().map(RunResult::separations).reduce(Separations.NONE, Separations::least),
                firstOf(failed, with));
    }

    /** How many of {@code runs} are among {@code events}; worst seed: the first of them. */
    private static Rate firstOf(List<RunResult> events, List<RunResult> runs) {
        return Rate.of(events.size(), runs.size(), events.stream().map(RunResult::seed).min(Long::compare)
                .orElse(null));
    }

    private static Rate collisions(List<RunResult> runs) {
        int events = (int) runs.stream().filter(r -> !r.collisions().isEmpty()).count();
        Long worst = runs.stream().filter(r -> !Double.isNaN(r.minSeparationM()))
                .min(Comparator.comparingDouble(RunResult::minSeparationM)).map(RunResult::seed).orElse(null);
        return Rate.of(events, runs.size(), worst);
    }

    private static Delta delta(int id, List<SeedPair> pairs, List<RunResult> with) {
        SummaryStatistics stats = new SummaryStatistics();
        Long worstSeed = null;
        double worst = Double.NEGATIVE_INFINITY;
        for (SeedPair p : pairs) {
            if (!p.comparable()) {
                continue;
            }
            Optional<DroneResult> w = drone(p.withAvoidance(), id);
            Optional<DroneResult> o = drone(p.withoutAvoidance(), id);
            if (w.isEmpty() || o.isEmpty()) {
                continue;
            }
            double d = w.get().flightTimeS() - o.get().flightTimeS();
            stats.addValue(d);
            if (d > worst) {
                worst = d;
                worstSeed = p.seed();
            }
        }
        int n = (int) stats.getN();
        double mean = n > 0 ? stats.getMean() : Double.NaN;
        double sd = n > 1 ? stats.getStandardDeviation() : Double.NaN;
        double half = n > 1 ? new TDistribution(n - 1).inverseCumulativeProbability(0.5 + CONFIDENCE / 2)
                * sd / Math.sqrt(n) : Double.NaN;
        List<RunResult> emergencies = with.stream().filter(r -> drone(r, id).map(DroneResult::emergencyLanded)
                .orElse(false)).toList();
        return new Delta(id, n, mean, sd, n > 0 ? stats.getMin() : Double.NaN, n > 0 ? stats.getMax() : Double.NaN,
                mean - half, mean + half, worstSeed, emergencies.size(), with.size(),
                emergencies.stream().map(RunResult::seed).min(Long::compare).orElse(null));
    }

    private static Optional<DroneResult> drone(RunResult r, int id) {
        return r.drones().stream().filter(d -> d.id() == id).findFirst();
    }
}
