package io.github.conaim.app.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Predicate;

/**
 * The one input/output path check of every command that reads and writes files. A command names
 * its inputs, then its outputs, before any work starts; each output is refused (an
 * {@link InputException}, exit 2, one line naming the option and the path) when
 * <ul>
 * <li>it, or one of its temporary siblings ({@code NAME.partial}, {@code NAME.tmp}, the
 *     {@code .NAME*.tmp} files of atomic writes), is or resolves (real path, through links) to an
 *     input file;</li>
 * <li>it lies inside an input folder where the command would read it back (a run folder of
 *     {@code report});</li>
 * <li>an input file (resolved through links) lies inside an output folder where the command
 *     writes (a run folder's files, a sweep's training folders, a plot folder);</li>
 * <li>a plot folder is a symbolic link: its files would be written into another tree;</li>
 * <li>a file is expected and a folder is there, or the other way round;</li>
 * <li>a path on the way to it is a regular file (an output "under" a file);</li>
 * <li>the place it would be created in is not writable.</li>
 * </ul>
 * Nothing is created here: the checks only look.
 */
final class PathGuard {

    /** An input: a file, or a folder with the files in it the command reads. */
    private record Input(String option, Path path, Path real, boolean folder, Predicate<Path> reads) {
    }

    private final List<Input> inputs = new ArrayList<>();

    /** Declares an input file (need not exist: the command's own check reports that). */
    PathGuard inputFile(String option, Path file) {
        if (file != null) {
            inputs.add(new Input(option, file, real(file), false, p -> false));
        }
        return this;
    }

    /**
     * Declares an input folder.
     *
     * @param reads which paths inside it the command reads (an output there is refused)
     */
    PathGuard inputFolder(String option, Path dir, Predicate<Path> reads) {
        if (dir != null) {
            inputs.add(new Input(option, dir, real(dir), true, reads));
        }
        return this;
    }

    /**
     * Checks an output file.
     *
     * @param option names it in messages, e.g. {@code --report}
     * @throws InputException when it must not or cannot be written
     */
    PathGuard outputFile(String option, Path file) {
        String what = option + " " + file;
        if (Files.isDirectory(file)) {
            throw new InputException(what + ": is a folder, expected a file");
        }
        if (Files.exists(file, LinkOption.NOFOLLOW_LINKS) && !Files.isRegularFile(file)) {
            throw new InputException(what + ": exists and is not a regular file");
        }
        Path name = file.getFileName();
        if (name == null) {
            throw new InputException(what + ": names no file");
        }
        List<Path> mine = new ArrayList<>();
        mine.add(file);
        mine.add(file.resolveSibling(name + ".partial"));
        mine.add(file.resolveSibling(name + ".tmp"));
        for (Path m : mine) {
            refuseInput(what, m, m != file);
        }
        // the temporary files of an atomic write: .NAME<random>.tmp beside the file
        String tmpPrefix = "." + name;
        for (Input in : inputs) {
            Path n = in.real.getFileName();
            if (!in.folder && n != null && n.toString().startsWith(tmpPrefix) && n.toString().endsWith(".tmp")
                    && sameFolder(in.real, real(file))) {
                throw new InputException(what + ": its temporary files would be named like the " + in.option + " "
                        + in.path + "; choose another output");
            }
        }
        createdIn(what, file.toAbsolutePath().getParent());
        if (Files.exists(file) && !Files.isWritable(file)) {
            throw new InputException(what + ": is read-only");
        }
        return this;
    }

    /**
     * Checks an output folder (created later if missing).
     *
     * @throws InputException when it must not or cannot be written
     */
    PathGuard outputFolder(String option, Path dir) {
        return outputFolder(option, dir, PathGuard::inRunFolder);
    }

    /**
     * Checks a folder of plots, every file of which the command writes; a symbolic link there is
     * refused, as writing through it would change files in another tree.
     *
     * @throws InputException when it must not or cannot be written
     */
    PathGuard plotFolder(String option, Path dir) {
        if (Files.isSymbolicLink(dir)) {
            String target;
            try {
                target = Files.readSymbolicLink(dir).toString();
            } catch (IOException e) {
                target = "elsewhere";
            }
            throw new InputException(option + " " + dir + ": is a symbolic link (to " + target + "); its plots would be"
                    + " written into another tree; remove the link or choose another report file");
        }
        return outputFolder(option, dir, rel -> true);
    }

    /**
     * @return whether {@code rel}, a path relative to a results folder, is a file of a run folder
     *         ({@code .../<slug>/seed-<n>/FILE}), which a run writes
     */
    static boolean inRunFolder(Path rel) {
        for (int i = 1; i + 1 < rel.getNameCount(); i++) {
            if (rel.getName(i).toString().matches("seed-\\d{1,18}")
                    && io.github.conaim.experiment.results.ResultsStore.parseSlug(rel.getName(i - 1).toString()).isPresent()) {
                return true;
            }
        }
        return false;
    }

    /**
     * Checks an output folder (created later if missing).
     *
     * @param writes which paths inside it the command writes: an input file there is refused
     * @throws InputException when it must not or cannot be written
     */
    PathGuard outputFolder(String option, Path dir, Predicate<Path> writes) {
        String what = option + " " + dir;
        if (Files.exists(dir) && !Files.isDirectory(dir)) {
            throw new InputException(what + ": is a file, expected a folder");
        }
        Path realDir = real(dir);
        for (Input in : inputs) {
            if (!in.folder && realDir.equals(in.real)) {
                throw new InputException(what + ": is the " + in.option + " " + in.path + "; choose another folder");
            }
            if (!in.folder && in.real.startsWith(realDir) && writes.test(realDir.relativize(in.real))) {
                throw new InputException(what + ": the " + in.option + " " + in.path + " lies inside it, where this"
                        + " command writes (" + realDir.relativize(in.real) + "); writing there would destroy the input;"
                        + " move the input or choose another folder");
            }
        }
        if (Files.isDirectory(dir)) {
            if (!Files.isWritable(dir)) {
                throw new InputException(what + ": the folder is read-only");
            }
        } else {
            createdIn(what, dir.toAbsolutePath().getParent());
        }
        return this;
    }

    private void refuseInput(String what, Path candidate, boolean temporary) {
        Path r = real(candidate);
        for (Input in : inputs) {
            if (!in.folder && r.equals(in.real)) {
                String self = temporary ? "its temporary file " + candidate + " is" : "is";
                throw new InputException(what + ": " + self + " the " + in.option + " " + in.path
                        + "; writing it would destroy the input; choose another output");
            }
            if (in.folder && r.startsWith(in.real) && in.reads.test(in.real.relativize(r))) {
                throw new InputException(what + ": lies inside the " + in.option + " " + in.path
                        + ", where it would be read as input; choose another output");
            }
        }
    }

    /** The nearest existing folder above a path to create must be a writable folder. */
    private static void createdIn(String what, Path parent) {
        Path p = parent;
        while (p != null && !Files.exists(p)) {
            p = p.getParent();
        }
        if (p == null) {
            return;
        }
        if (!Files.isDirectory(p)) {
            throw new InputException(what + ": " + p + " is a file, not a folder, so nothing can be created under it");
        }
        if (!Files.isWritable(p)) {
            throw new InputException(what + ": cannot create it in " + p + ", which is read-only");
        }
    }

    private static boolean sameFolder(Path a, Path b) {
        Path pa = a.getParent();
        Path pb = b.getParent();
        return pa != null && pa.equals(pb);
    }

    /**
     * @return the real path: of the file if it exists, else of its nearest existing ancestor with
     *         the rest appended (so a link in the folder chain resolves)
     */
    static Path real(Path p) {
        Path abs = p.toAbsolutePath().normalize();
        Path existing = abs;
        List<Path> rest = new ArrayList<>();
        while (existing != null && !Files.exists(existing)) {
            rest.add(0, existing.getFileName());
            existing = existing.getParent();
        }
        if (existing == null) {
            return abs;
        }
        Path r;
        try {
            r = existing.toRealPath();
        } catch (IOException e) {
            r = existing;
        }
        for (Path n : rest) {
            r = r.resolve(n);
        }
        return r;
    }
}
