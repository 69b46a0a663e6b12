#!/usr/bin/env python3
"""The bash completion, in a plain bash without bash-completion.

    python3 tests/dist/completion_test.py /path/to/railwave /path/to/railwave.bash

Sources the script in `bash --norc`, sets COMP_WORDS, COMP_CWORD, COMP_LINE
and COMP_POINT as bash does for a typed line (its default COMP_WORDBREAKS
splits --opt=value at the =), calls the completion function and reads
COMPREPLY: subcommands, each subcommand's options (all those of its --help,
and only those), the known values of options, --opt=value, files and
directories. The program's build directory is put first on PATH, as an
installed railwave would be found. Standard library only.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

RAILWAVE = SCRIPT = None  # set from argv in main

DRIVER = r'''
source "$1" || exit 3
shift
COMP_WORDS=("$@")
COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
complete -p railwave >/dev/null || exit 4
_railwave railwave "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"
printf '%s\n' "${COMPREPLY[@]}"
'''


def words_of(line):
    """The words bash gives a completion function for `line` (the cursor
    at its end): split at blanks and around "=", an empty word after a
    trailing blank."""
    words = []
    for w in line.split(" "):
        words += [p for p in re.split(r"(=)", w) if p] or [""]
    return words


def help_options(text):
    """The long options of a help text: on the lines that start with "  -",
    the words before the first two spaces."""
    found = set()
    for line in text.split("\n"):
        if line.startswith("  -"):
            found.update(re.findall(r"--[a-z][a-z0-9-]*", line[2:].split("  ")[0]))
    return found


class Completion(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.bash = shutil.which("bash")
        if not cls.bash:
            raise unittest.SkipTest("bash is not installed")
        cls.dir = tempfile.TemporaryDirectory(prefix="railwave-completion-")
        cls.cwd = cls.dir.name
        for name in ("run.csv", "track.ini", "notes.txt"):
            open(os.path.join(cls.cwd, name), "w").close()
        os.mkdir(os.path.join(cls.cwd, "frames"))
        bindir = os.path.dirname(os.path.abspath(RAILWAVE))
        # a headless build lists tui but has no explorer, nor its options
        cls.has_tui = subprocess.run([RAILWAVE, "tui", "--help"], capture_output=True,
                                     timeout=60).returncode == 0
        cls.env = {"PATH": bindir + os.pathsep + os.environ.get("PATH", "/usr/bin:/bin"),
                   "HOME": cls.cwd, "LC_ALL": "C"}

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def complete(self, line):
        """COMPREPLY for the typed line, as a list."""
        words = words_of(line)
        env = dict(self.env, COMP_LINE=line, COMP_POINT=str(len(line)))
        p = subprocess.run([self.bash, "--norc", "--noprofile", "-c", DRIVER, "driver", SCRIPT,
                            *words], capture_output=True, text=True, cwd=self.cwd, env=env,
                           timeout=60)
        self.assertEqual((p.returncode, p.stderr), (0, ""), line)
        return [w for w in p.stdout.split("\n") if w]

    def assertCompletes(self, line, expected):
        self.assertEqual(sorted(self.complete(line)), sorted(expected), repr(line))

    def help(self, *args):
        """The help text; empty for a subcommand the build lacks (exit 1)."""
        p = subprocess.run([RAILWAVE, *args, "--help"], capture_output=True, text=True,
                           timeout=60)
        self.assertIn(p.returncode, (0, 1), p.stderr)
        return p.stdout

    def test_subcommands(self):
        self.assertCompletes("railwave pr", ["presets", "profile"])
        self.assertCompletes("railwave ", ["profile", "run", "sweep", "merge", "presets",
                                           "modes", "tui", "render"])
        self.assertCompletes("railwave m", ["merge", "modes"])
        self.assertCompletes("railwave --v", ["--version"])

    def test_options_by_prefix(self):
        self.assertCompletes("railwave profile --veh", ["--vehicle"])
        self.assertCompletes("railwave sweep --veh", ["--vehicle", "--vehicles"])
        self.assertCompletes("railwave render --cam", ["--camera"])
        self.assertCompletes("railwave run --snap", ["--snapshot"])

    def test_every_option_of_every_subcommand_and_no_other(self):
        for sub in ("profile", "run", "sweep", "tui", "render", "presets", "modes"):
            with self.subTest(sub=sub):
                self.assertEqual(set(self.complete("railwave %s --" % sub)),
                                 help_options(self.help(sub)))

    def test_known_values(self):
        self.assertCompletes("railwave sweep --method ", ["exact", "fe"])
        self.assertCompletes("railwave render --camera ", ["side", "perspective", "follow"])
        self.assertCompletes("railwave profile --format ", ["csv", "json"])
        self.assertCompletes("railwave modes --format ", ["text", "csv", "json"])
        self.assertCompletes("railwave modes --vehicle ",
                             ["A", "C", "D", "single", "quarter", "track.ini", "frames"])
        self.assertCompletes("railwave modes --sp", ["--speeds"])
        self.assertCompletes("railwave run --rail ", ["R65", "UIC60"])
        self.assertCompletes("railwave sweep --season ", ["summer", "winter"])
        self.assertCompletes("railwave run --model ", ["loads", "vehicle"])
        self.assertCompletes("railwave sweep --contact ", ["hertz", "linear"])
        self.assertCompletes("railwave profile --support ",
                             ["linear", "tensionless", "hardening"])
        self.assertCompletes("railwave run --rail-model ", ["euler-bernoulli", "timoshenko"])
        self.assertCompletes("railwave profile --sleepers ", ["smeared", "discrete"])
        self.assertCompletes("railwave run --track-class FRA", ["FRA1", "FRA2", "FRA3", "FRA4",
                                                                 "FRA5", "FRA6"])

    def test_vehicles_and_tracks_are_presets_and_ini_files(self):
        # the presets, the INI file, and the directory to look into
        self.assertCompletes("railwave profile --vehicle ",
                             ["A", "C", "D", "single", "quarter", "track.ini", "frames"])
        self.assertCompletes("railwave run --track ",
                             ["default", "soft", "transition", "jointed", "concrete",
                              "concrete-timoshenko", "zhai", "track.ini", "frames"])
        if self.has_tui:
            self.assertCompletes("railwave tui --scenario ", ["track.ini", "frames"])

    def test_option_equals_value(self):
        self.assertCompletes("railwave profile --vehicle=", ["A", "C", "D", "single", "quarter",
                                                              "track.ini", "frames"])
        self.assertCompletes("railwave profile --vehicle=s", ["single"])
        self.assertCompletes("railwave sweep --method=e", ["exact"])
        # a value given with = is not taken for the next word's option
        self.assertCompletes("railwave sweep --method=fe --cam", [])
        self.assertCompletes("railwave render --camera=side --cam", ["--camera"])

    def test_lists(self):
        self.assertCompletes("railwave sweep --vehicles A,C,",
                             ["A,C,A", "A,C,C", "A,C,D", "A,C,single", "A,C,quarter",
                              "A,C,track.ini", "A,C,frames"])
        self.assertCompletes("railwave sweep --seasons summer,w", ["summer,winter"])

    def test_files_and_directories(self):
        everything = ["run.csv", "track.ini", "notes.txt", "frames"]
        self.assertCompletes("railwave run --out ", everything)
        self.assertCompletes("railwave sweep --png ", everything)
        self.assertCompletes("railwave modes --out ", everything)
        self.assertCompletes("railwave render --out ", ["frames"])
        if self.has_tui:
            self.assertCompletes("railwave tui --record-dir ", ["frames"])
        self.assertCompletes("railwave render --font n", ["notes.txt"])
        # merge takes the shards' CSV files (and directories to go into)
        self.assertCompletes("railwave merge ", ["run.csv", "frames"])
        self.assertCompletes("railwave merge run.csv --o", ["--out"])
        self.assertCompletes("railwave sweep --out ", everything)
        self.assertCompletes("railwave sweep --stats ", everything)
        self.assertCompletes("railwave merge a.csv --stats ", everything)

    def test_values_are_counted(self):
        # --snapshot T FILE: nothing for the time, files for the file
        self.assertCompletes("railwave run --snapshot ", [])
        self.assertCompletes("railwave run --snapshot 0.5 r", ["run.csv"])
        self.assertCompletes("railwave run --snapshot 0.5 run.csv --sn", ["--snapshot"])
        # numbers: nothing to offer; after a value and after --force, options
        self.assertCompletes("railwave profile --speed ", [])
        self.assertCompletes("railwave profile --speed 100 --sp", ["--speed"])
        self.assertCompletes("railwave render --force --fo", ["--force", "--font"])
        # an abbreviation getopt accepts is an option with its value
        self.assertCompletes("railwave sweep --meth ", ["exact", "fe"])


if __name__ == "__main__":
    RAILWAVE, SCRIPT = (os.path.abspath(sys.argv.pop(1)) for _ in range(2))
    unittest.main(verbosity=2)
