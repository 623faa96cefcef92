package org.collisionsim.cli;

import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import org.collisionsim.api.InputException;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/** The command line: {@code collisionsim run|battery|emulate|bench|protocols ...}. */
@Command(name = "collisionsim", mixinStandardHelpOptions = true, version = "CollisionSimulator 0.1.0",
        description = "Multicopter collision avoidance simulator: flies virtual ArduCopter drones on missions and "
                + "runs a beacon-based avoidance protocol between them.",
        subcommands = {RunCommand.class, BatteryCommand.class, EmulateCommand.class, BenchCommand.class,
                ScenarioCommand.class, ProtocolsCommand.class, BatteryResumeCommand.class,
                BatteryTaskCommand.class, BatteryReportCommand.class, GuiCommand.class})
public final class Main implements Runnable {

    /** Exit code for bad input (files, options). */
    public static final int EXIT_BAD_INPUT = 2;
    /** Exit code for a failure that is not the user's input (I/O, a vehicle that would not start). */
    public static final int EXIT_FAILURE = 1;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }

    public static void main(String[] args) {
        // A double-clicked jar (or java -jar without arguments) opens the desktop when there is a display.
        System.exit(execute(args.length == 0 && !GraphicsEnvironment.isHeadless() ? new String[] {"gui"} : args));
    }

    /** Runs a command line and returns its exit code; bad input never shows a stack trace. */
    public static int execute(String... args) {
        return execute(new CommandLine(new Main()), args);
    }

    /** As {@link #execute(String...)}, with picocli's messages and errors going to these writers (tests). */
    public static int execute(PrintWriter out, PrintWriter err, String... args) {
        CommandLine cli = new CommandLine(new Main());
        cli.setOut(out);
        cli.setErr(err);
        return execute(cli, args);
    }

    private static int execute(CommandLine cli, String... args) {
        cli.setParameterExceptionHandler((ex, a) -> {
            PrintWriter err = ex.getCommandLine().getErr();
            err.println("collisionsim: " + ex.getMessage());
            CommandLine.UnmatchedArgumentException.printSuggestions(ex, err);
            // The qualified name starts with the program's own ("collisionsim run"), so it is named once.
            err.println("Try '" + ex.getCommandLine().getCommandSpec().qualifiedName() + " --help'.");
            return EXIT_BAD_INPUT;
        });
        cli.setExecutionExceptionHandler((ex, commandLine, parseResult) -> {
            PrintWriter err = commandLine.getErr();
            if (ex instanceof InputException) {
                err.println("collisionsim: " + ex.getMessage());
                return EXIT_BAD_INPUT;
            }
            if (ex instanceof IOException || ex instanceof UncheckedIOException) {
                err.println("collisionsim: " + ex.getMessage());
                return EXIT_FAILURE;
            }
            err.println("collisionsim: internal error: " + ex);
            ex.printStackTrace(err);
            return EXIT_FAILURE;
        });
        return cli.execute(args);
    }
}
