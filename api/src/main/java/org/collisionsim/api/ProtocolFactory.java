package org.collisionsim.api;

import java.nio.file.Path;
import java.util.List;

/**
 * A protocol plug-in, found with {@link java.util.ServiceLoader}: list the implementing class in
 * {@code META-INF/services/org.collisionsim.api.ProtocolFactory} of the program or of a jar given with
 * {@code --protocol-jar} (or dropped in {@code protocols/}). It needs a public no-argument constructor.
 *
 * <p>The engine calls it once per run: {@link #configure} reads the protocol's own properties file, and the
 * returned {@link Protocol} makes one {@link DroneProtocol} per drone.
 */
public interface ProtocolFactory {

    /** What {@code --protocol} picks it by: lower case letters, digits and dashes, unique among the plug-ins. */
    String name();

    /** One line for {@code collisionsim protocols}. */
    String description();

    /** Every parameter its properties file may set, in file order. */
    List<Parameter> parameters();

    /**
     * Reads and validates the protocol's properties ({@code key = value} lines); {@code file} null means every
     * default. Bad content is an {@link InputException} naming the file, the line and the key (one line to the
     * user); {@link Parameters#load} does exactly that for a list of {@link Parameter}s.
     */
    Protocol configure(Path file) throws InputException;
}
