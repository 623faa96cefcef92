package org.collisionsim.link;

import java.util.List;

/**
 * One shared radio channel, as a network simulator models it: frames go on the air at a time, take airtime,
 * defer to each other and collide, and reach receivers later (or not). Unlike a {@link LinkModel}'s per-beacon
 * verdict, a frame's fate depends on every other frame around it. Driven only by the caller's times (no thread,
 * no wall clock): the same calls give the same receptions.
 *
 * <p>Nodes are numbered 0 .. n−1. Times never go backwards: {@link #advance} to {@code t} first, then place and
 * transmit at {@code t}.
 */
public interface Channel extends AutoCloseable {

    /** Node {@code node} is here from now on (UTM metres, altitude metres). */
    void place(int node, double xM, double yM, double zM);

    /** Node {@code node} hands the channel a frame of {@code sizeBytes} (its payload), now. */
    void transmit(int node, long frameId, int sizeBytes);

    /** Runs the channel to {@code nowNanos}: the receptions completed by then, in time order. */
    List<Reception> advance(long nowNanos);

    /** What every node saw so far, node by node. */
    List<ChannelCounters> counters();

    /** Frees what the channel holds (a process, for ns-3); nothing is received after. */
    @Override
    void close();
}
