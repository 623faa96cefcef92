package org.collisionsim.link;

/** Receptions between drones {@code fromM} to {@code toM} apart: {@code delivered} of {@code attempts}. */
public record DistanceBin(double fromM, double toM, long attempts, long delivered) {

    public double ratio() {
        return attempts == 0 ? Double.NaN : delivered / (double) attempts;
    }
}
