package org.collisionsim.link;

/**
 * 802.11a (OFDM, 20 MHz) timing: how long a frame occupies the channel, and the DCF's waits (IEEE 802.11-2016
 * §17.4: slot 9 µs, SIFS 16 µs, DIFS = SIFS + 2 slots, CWmin 15, CCA time 4 µs).
 */
public final class Airtime {

    public static final long SLOT_NS = 9_000;
    public static final long DIFS_NS = 16_000 + 2 * SLOT_NS;
    public static final int CW_MIN_SLOTS = 15;
    /** How long a receiver takes to sense a frame that began (aCCATime, 4 µs for OFDM at 20 MHz). */
    public static final long CCA_NS = 4_000;
    /** What the MAC adds to a payload: the data header (24), the LLC/SNAP header (8) and the FCS (4). */
    public static final int MAC_OVERHEAD_BYTES = 24 + 8 + 4;

    /** Preamble (16 µs) and SIGNAL field (4 µs), sent at 6 Mbit/s whatever the rate. */
    private static final long PLCP_NS = 20_000;
    private static final long SYMBOL_NS = 4_000;
    /** SERVICE field (16 bits) and tail (6 bits) around the frame's bits. */
    private static final int SERVICE_AND_TAIL_BITS = 16 + 6;

    private Airtime() {
    }

    /** Time on the air of a frame carrying {@code payloadBytes} at {@code rateMbps} (6, 9, 12 ... 54). */
    public static long frameNs(int payloadBytes, int rateMbps) {
        int bitsPerSymbol = rateMbps * 4; // a 4 µs symbol carries rate × 4 µs data bits
        long bits = SERVICE_AND_TAIL_BITS + 8L * (payloadBytes + MAC_OVERHEAD_BYTES);
        long symbols = (bits + bitsPerSymbol - 1) / bitsPerSymbol;
        return PLCP_NS + SYMBOL_NS * symbols;
    }
}
