package org.collisionsim.protocol.dtn;

/**
 * A message's identity in the whole run: the drone that made it and its sequence number there (from 1), as a DTN
 * bundle is named by its source and creation sequence (RFC 9171 §4.2.2). On the air a source takes 16 bits and a
 * sequence number 31.
 */
record MessageId(int source, int seq) {

    MessageId {
        if (source < 1 || source > 0xffff || seq < 1) {
            throw new IllegalArgumentException("no message id " + source + "-" + seq);
        }
    }

    /** The id as one number: the source in the high 32 bits, the sequence number in the low ones. */
    long key() {
        return ((long) source << 32) | seq;
    }

    static MessageId ofKey(long key) {
        return new MessageId((int) (key >>> 32), (int) key);
    }

    /** {@code source-seq}, as the CSV files and the log write it. */
    @Override
    public String toString() {
        return source + "-" + seq;
    }
}
