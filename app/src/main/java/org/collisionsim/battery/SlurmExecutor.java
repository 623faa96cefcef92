package org.collisionsim.battery;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;
import org.collisionsim.api.InputException;

/**
 * Runs a plan as one Slurm job array: task i runs {@code collisionsim battery-task PLAN i} and writes run i's
 * folder into the battery folder, which every node must see (a shared file system). The batch script and the
 * tasks' output go to slurm/ in the battery folder; the program itself is copied there when it is one jar, so
 * that a rebuild while the array waits does not change what the tasks run.
 */
public final class SlurmExecutor {

    public static final String NAME = "slurm";
    /** In slurm/ of the battery folder: the id of every array submitted for it, one a line. */
    public static final String JOBS_FILE = "jobs.txt";
    private static final long SUBMIT_TIMEOUT_S = 60;

    private final String partition;
    private final Integer arraySize;

    /**
     * @param partition the partition to submit to, or null for the cluster's default
     * @param arraySize at most this many tasks run at once ({@code --array=...%K}), or null for no limit
     */
    public SlurmExecutor(String partition, Integer arraySize) {
        this.partition = partition;
        this.arraySize = arraySize;
    }

    /** Submits the runs (all of a new plan, the missing ones on resume) and returns the job id. */
    public String submit(Path batteryDir, List<PlannedRun> runs) throws IOException, InputException {
        if (runs.isEmpty()) {
            throw new IllegalArgumentException("nothing to submit");
        }
        Path slurmDir = batteryDir.toAbsolutePath().resolve("slurm");
        Files.createDirectories(slurmDir);
        Path script = slurmDir.resolve("battery.sbatch");
        Files.writeString(script, script(batteryDir.toAbsolutePath(), slurmDir, runs), StandardCharsets.UTF_8);
        List<String> command = List.of("sbatch", "--parsable", script.toString());
        Process p;
        try {
            p = new ProcessBuilder(command).redirectErrorStream(true).start();
        } catch (IOException e) {
            throw new InputException("--executor slurm: cannot run sbatch (is Slurm installed here?): "
                    + e.getMessage());
        }
        String output;
        try {
            if (!p.waitFor(SUBMIT_TIMEOUT_S, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                throw new IOException("sbatch did not answer within " + SUBMIT_TIMEOUT_S + " s");
            }
            output = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).strip();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException("interrupted while submitting");
        }
        if (p.exitValue() != 0) {
            throw new IOException("sbatch refused the array: " + output.lines().collect(Collectors.joining("; ")));
        }
        // --parsable: "jobid" or "jobid;cluster"
        String job = output.lines().reduce((a, b) -> b).orElse("").split(";")[0].strip();
        // every array of this battery, for squeue/scancel (a resumed battery adds one)
        Files.writeString(slurmDir.resolve(JOBS_FILE), job + "\n", StandardCharsets.UTF_8, StandardOpenOption.CREATE,
                StandardOpenOption.APPEND);
        return job;
    }

    private String script(Path batteryDir, Path slurmDir, List<PlannedRun> runs) throws IOException {
        StringBuilder sb = new StringBuilder("#!/bin/bash\n");
        sb.append("#SBATCH --job-name=collisionsim-battery\n");
        sb.append("#SBATCH --output=").append(slurmDir.resolve("task-%A_%a.out")).append('\n');
        sb.append("#SBATCH --array=").append(ranges(runs.stream().map(PlannedRun::index).toList()))
                .append(arraySize == null ? "" : "%" + arraySize).append('\n');
        sb.append("#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n");
        if (partition != null) {
            sb.append("#SBATCH --partition=").append(partition).append('\n');
        }
        sb.append("exec ").append(quote(ProcessHandle.current().info().command().orElse("java")))
                .append(" -Dcollisionsim.home=").append(quote(Path.of(System.getProperty("collisionsim.home", ".")).toAbsolutePath().toString()))
                .append(" -cp ").append(quote(classPath(slurmDir)))
                .append(" org.collisionsim.cli.Main battery-task ")
                .append(quote(batteryDir.resolve(BatteryPlan.FILE).toString())).append(" \"$SLURM_ARRAY_TASK_ID\"\n");
        return sb.toString();
    }

    /** This program's class path; a single jar is copied beside the script first. */
    private static String classPath(Path slurmDir) throws IOException {
        String cp = System.getProperty("java.class.path");
        Path single = Path.of(cp);
        if (!cp.contains(File.pathSeparator) && cp.endsWith(".jar") && Files.isRegularFile(single)) {
            Path copy = slurmDir.resolve("collisionsim.jar");
            Files.copy(single, copy, StandardCopyOption.REPLACE_EXISTING);
            return copy.toString();
        }
        return Arrays.stream(cp.split(File.pathSeparator)).map(e -> Path.of(e).toAbsolutePath().toString())
                .collect(Collectors.joining(File.pathSeparator));
    }

    /** Indexes as Slurm's array notation: 0-5,8,10-12. */
    static String ranges(List<Integer> sortedIndexes) {
        List<String> parts = new ArrayList<>();
        int i = 0;
        while (i < sortedIndexes.size()) {
            int start = sortedIndexes.get(i);
            int end = start;
            while (i + 1 < sortedIndexes.size() && sortedIndexes.get(i + 1) == end + 1) {
                end = sortedIndexes.get(++i);
            }
            parts.add(start == end ? Integer.toString(start) : start + "-" + end);
            i++;
        }
        return String.join(",", parts);
    }

    private static String quote(String s) {
        return "'" + s.replace("'", "'\\''") + "'";
    }
}
