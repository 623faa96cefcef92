package org.collisionsim.mission;

import org.collisionsim.api.InputException;
import java.nio.file.Path;
import java.util.List;

/** Reads the missions held in one file. Implementations are stateless and thread-safe. */
public interface MissionReader {

    /** The minimum flight altitude of SPEC §4, metres above home. */
    double DEFAULT_MIN_ALTITUDE_M = 5;

    /**
     * @param file          the file to read
     * @param minAltitudeM  no waypoint flies lower than this (metres above home)
     * @return the file's missions in file order, at least one
     * @throws InputException naming the file and, when known, the line at fault
     */
    List<Mission> read(Path file, double minAltitudeM) throws InputException;

    default List<Mission> read(Path file) throws InputException {
        return read(file, DEFAULT_MIN_ALTITUDE_M);
    }
}
