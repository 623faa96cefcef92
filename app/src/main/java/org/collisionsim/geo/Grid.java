package org.collisionsim.geo;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;
import java.util.function.IntConsumer;

/**
 * Nodes in square cells of a fixed width, so the nodes within that width of a point are found in the 3 × 3 cells
 * around it instead of among all of them: what keeps a thousand drones cheap (the carrier-sense channel's reach,
 * the collision check's close pairs).
 */
public final class Grid {

    private final double cellM;
    private final Map<Long, int[]> cells = new HashMap<>();
    private final Map<Long, Integer> sizes = new HashMap<>();
    private final long[] cellOf;
    private final boolean[] placed;

    public Grid(int nodes, double cellM) {
        this.cellM = cellM;
        this.cellOf = new long[nodes];
        this.placed = new boolean[nodes];
    }

    /** Node {@code node} (0 .. nodes − 1) is at {@code (xM, yM)} from now on. */
    public void move(int node, double xM, double yM) {
        long cell = key((int) Math.floor(xM / cellM), (int) Math.floor(yM / cellM));
        if (placed[node] && cellOf[node] == cell) {
            return;
        }
        if (placed[node]) {
            remove(node, cellOf[node]);
        }
        placed[node] = true;
        cellOf[node] = cell;
        int size = sizes.getOrDefault(cell, 0);
        int[] slots = cells.computeIfAbsent(cell, k -> new int[8]);
        if (size == slots.length) {
            slots = Arrays.copyOf(slots, size * 2);
            cells.put(cell, slots);
        }
        slots[size] = node;
        sizes.put(cell, size + 1);
    }

    /** Every placed node in the cells around {@code (xM, yM)}, the caller's own among them. */
    public void near(double xM, double yM, IntConsumer each) {
        int cx = (int) Math.floor(xM / cellM);
        int cy = (int) Math.floor(yM / cellM);
        for (int dx = -1; dx <= 1; dx++) {
            for (int dy = -1; dy <= 1; dy++) {
                long cell = key(cx + dx, cy + dy);
                int[] slots = cells.get(cell);
                int size = slots == null ? 0 : sizes.get(cell);
                for (int i = 0; i < size; i++) {
                    each.accept(slots[i]);
                }
            }
        }
    }

    private void remove(int node, long cell) {
        int[] slots = cells.get(cell);
        int size = sizes.get(cell);
        for (int i = 0; i < size; i++) {
            if (slots[i] == node) {
                slots[i] = slots[--size];
                break;
            }
        }
        if (size == 0) {
            cells.remove(cell);
            sizes.remove(cell);
        } else {
            sizes.put(cell, size);
        }
    }

    private static long key(int cx, int cy) {
        return ((long) cx << 32) | (cy & 0xffffffffL);
    }
}
