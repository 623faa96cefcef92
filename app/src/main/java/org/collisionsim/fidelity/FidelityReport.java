package org.collisionsim.fidelity;

import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * The fidelity tool's answer for one scenario: per drone its phases on the reference and on the emulator side by side
 * ({@link PhaseComparison}) and, when both tracks are at hand, the largest position error at equal time since AUTO.
 *
 * @param drones per drone, in id order
 */
public record FidelityReport(String scenario, String reference, List<Drone> drones) {

    /**
     * One drone.
     *
     * @param pathError null when the reference is recorded phases only (no track)
     */
    public record Drone(int id, double cruiseMps, PhaseComparison phases, PathError pathError) {
    }

    public FidelityReport {
        drones = List.copyOf(drones);
    }

    /**
     * Compares the drones that both sides flew; {@code referenceTracks} may be empty (recorded phases only).
     *
     * @throws IllegalArgumentException naming the emulated drone whose track lacks a phase
     */
    public static FidelityReport of(String scenario, String reference, Map<Integer, FlightPhases> referencePhases,
                                    Map<Integer, DroneFlights.Flight> referenceTracks, DroneFlights emulator) {
        List<Drone> drones = emulator.byId().entrySet().stream()
                .filter(e -> referencePhases.containsKey(e.getKey()))
                .sorted(Map.Entry.comparingByKey())
                .map(e -> {
                    DroneFlights.Flight ref = referenceTracks.get(e.getKey());
                    return new Drone(e.getKey(), e.getValue().cruiseMps(),
                            PhaseComparison.of(referencePhases.get(e.getKey()), e.getValue().phases()),
                            ref == null ? null : PathError.between(ref.track(), e.getValue().track()));
                })
                .toList();
        return new FidelityReport(scenario, reference, drones);
    }

    public boolean within() {
        return drones.stream().allMatch(d -> d.phases().within());
    }

    public String format() {
        StringBuilder out = new StringBuilder();
        out.append(scenario).append(": ").append(reference).append(" vs the emulator, seconds of each vehicle's own ")
                .append("clock\n");
        for (Drone d : drones) {
            out.append(String.format(Locale.ROOT, "drone %d (%.1f m/s)%n", d.id(), d.cruiseMps()));
            out.append(PhaseComparison.header(reference)).append('\n');
            d.phases().rows().forEach(r -> out.append(r.format()).append('\n'));
            if (d.pathError() != null) {
                out.append(String.format(Locale.ROOT, "  largest position error at equal time since AUTO: %.1f m "
                        + "(%.1f s after AUTO)%n", d.pathError().largestM(), d.pathError().atSinceAutoS()));
            }
        }
        out.append(within() ? "every phase within its bound\n" : "some phases outside their bounds (OVER)\n");
        return out.toString();
    }
}
