#!/usr/bin/env python3
"""The files the commands read: vehicle and track INI files that cannot be
read or are malformed, what inih would let pass silently, and user files
that work.

    python3 tests/app/cli_input_files_test.py /path/to/railwave

Drives the real program: a bad file is exit status 2 and one line naming
the file, its line and the offending value. The masses sections of vehicle
files are cli_vehicle_test.py's. Standard library only; the shared helpers
are in cli_common.py.
"""
import json
import os
import sys

import cli_common as cli
from cli_common import ScratchTest, rw


class InputFilesTest(ScratchTest):
    """Files that cannot be read, and malformed ones: the file and its line."""

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        # line 5 holds the bad number
        cls.bad_number = cls.s.file("badnum.ini",
                                    "[vehicle]\nname = X\n[formula]\nsections = 1\n"
                                    "bogie_base_m = abc\n")
        # line 3 is not INI at all
        cls.bad_syntax = cls.s.file("badsyntax.ini",
                                    "[vehicle]\nname = X\nthis is not ini\n[wheels]\n"
                                    "wheel_m_kN = 0 : 100\n")
        # line 4: a segment with a malformed modulus
        cls.bad_track = cls.s.file("badtrack.ini",
                                   "[track]\nmodulus_MPa = 30\n[segments]\n50 = 8o\n")
        cls.bad_key = cls.s.file("badkey.ini", "[track]\nmodulus_MPa = 30\nstiffness = 4\n")
        cls.missing = os.path.join(cls.s.path, "does-not-exist.ini")

    def test_unreadable_files(self):
        self.check_bad(["profile", "--vehicle", self.missing], self.missing)
        self.check_bad(["run", "--track", self.missing], self.missing)
        self.check_bad(["profile", "--vehicle", self.s.path + "/"], self.s.path)

    def test_malformed_files_name_the_line(self):
        self.check_bad(["profile", "--vehicle", self.bad_number], self.bad_number, "line 5",
                       "'abc'")
        self.check_bad(["profile", "--vehicle", self.bad_syntax], self.bad_syntax, "line 3")
        self.check_bad(["run", "--track", self.bad_track], self.bad_track, "line 4", "'8o'")
        self.check_bad(["run", "--track", self.bad_key], self.bad_key, "line 3", "stiffness")

    def test_device_or_pipe_as_a_file(self):
        self.check_bad(["profile", "--vehicle", "/dev/zero"], "/dev/zero", "not a regular file")
        self.check_bad(["profile", "--track", "/dev/urandom"], "/dev/urandom",
                       "not a regular file")
        fifo = os.path.join(self.s.path, "fifo.ini")
        os.mkfifo(fifo)
        try:
            self.check_bad(["profile", "--track", fifo], fifo, "not a regular file")
        finally:
            os.unlink(fifo)
        big = self.s.file("big.ini", "[track]\nmodulus_MPa = 30\n" + ";\n" * (600 * 1024))
        self.check_bad(["profile", "--track", big], big, "1 MiB")

    def test_user_files(self):
        veh = self.s.file("two.ini", "; two wheels, explicit\n[vehicle]\nname = pair\n"
                                     "[wheels]\nwheel_m_kN = 0 : 100\nwheel_m_kN = -1.8 : 100\n")
        trk = self.s.file("mine.ini", "[track]\nrail = UIC60\nmodulus_MPa = 40\n"
                                      "[segments]\n20 = 80 : 40\n[joints]\nspacing_m = 12.5\n"
                                      "[random]\nlo_MPa = 55\nhi_MPa = 236\ncorr_m = 3\n"
                                      "seed = 7\n")
        code, out, err = rw("run", "--track", trk, "--vehicle", veh, "--distance", "20")
        self.assertEqual(code, 0, err)
        self.assertEqual(out.splitlines()[0], "t_s,x_m,w_mm")
        code, out, err = rw("profile", "--vehicle", veh, "--format", "json")
        self.assertEqual(code, 0, err)
        j = json.loads(out)
        self.assertEqual(j["inputs"]["vehicle"], "pair")
        self.assertEqual([w["offset_m"] for w in j["inputs"]["wheels"]], [0, -1.8])


class IniStrictnessTest(ScratchTest):
    """INI files: what inih would let pass silently is refused with its line."""

    def write(self, name, data):
        p = os.path.join(self.s.path, name)
        with open(p, "wb") as f:
            f.write(data if isinstance(data, bytes) else data.encode())
        return p

    def test_key_given_twice(self):
        # inih let the last one win: the vehicle was named b
        veh = self.write("twice.ini", "[vehicle]\nname = a\nname = b\n[wheels]\n"
                                      "wheel_m_kN = 0 : 100\n")
        self.check_bad(["profile", "--vehicle", veh], veh, "line 3:", "name given twice",
                       "[vehicle]", "first on line 2")
        trk = self.write("twice-track.ini", "[track]\nmodulus_MPa = 30\nrail = R65\n"
                                            "modulus_MPa = 60\n")
        self.check_bad(["profile", "--track", trk], trk, "line 4:", "modulus_MPa given twice",
                       "first on line 2")
        seg = self.write("twice-segment.ini", "[segments]\n50 = 40\n70 = 30\n50 = 41\n")
        self.check_bad(["run", "--track", seg], seg, "line 4:", "50 given twice",
                       "[segments]", "first on line 2")
        # inih keeps 49 characters of a name; keys that differ after them differ
        zeros = "0" * 55
        long = self.write("long-keys.ini", f"[segments]\n{zeros}10 = 40\n{zeros}20 = 41\n")
        code, _, err = rw("run", "--track", long, "--distance", "5")
        self.assertEqual(code, 0, err)

    def test_section_given_twice(self):
        # the second [body] would have overwritten the first one's keys
        veh = self.write("twice-section.ini", "[body]\nmass_t = 10\n[bogie]\nmass_t = 2\n"
                                              "[body]\npitch_inertia_tm2 = 5\n")
        self.check_bad(["profile", "--vehicle", veh], veh, "line 5:", "[body] given twice",
                       "first on line 1")
        # even with nothing between them, and after a byte order mark
        trk = self.write("twice-track-section.ini", "\ufeff[track]\n[track]\nrail = R65\n")
        self.check_bad(["profile", "--track", trk], trk, "line 2:", "[track] given twice",
                       "first on line 1")

    def test_wheels_repeat_their_key(self):
        # one wheel_m_kN line per wheel is the format, not a duplicate
        veh = self.write("pair.ini", "[vehicle]\nname = pair\n[wheels]\n"
                                     "wheel_m_kN = 0 : 100\nwheel_m_kN = -1.8 : 120\n")
        code, out, err = rw("profile", "--vehicle", veh, "--format", "json")
        self.assertEqual(code, 0, err)
        self.assertEqual(len(json.loads(out)["inputs"]["wheels"]), 2)

    def test_nul_byte_in_a_line(self):
        # fgets stopped at the NUL: "name = a" was read and the rest dropped
        veh = self.write("nul.ini", b"[vehicle]\nname = a\x00b\n[wheels]\n"
                                    b"wheel_m_kN = 0 : 100\n")
        self.check_bad(["profile", "--vehicle", veh], veh, "line 2:", "a NUL byte in the line")
        trk = self.write("nul-comment.ini", b"[track]\n; \x00\nmodulus_MPa = 30\n")
        self.check_bad(["profile", "--track", trk], trk, "line 2:", "a NUL byte")

    def test_line_length_limit_is_what_the_message_says(self):
        def line(n, end="\n"):
            text = "; " + "x" * (n - 2)
            self.assertEqual(len(text), n)
            return "[track]" + end + text + end + "rail = R65" + end
        for end in ("\n", "\r\n"):
            with self.subTest(line_break=repr(end)):
                longest = self.write("longest.ini", line(197, end))
                code, _, err = rw("profile", "--track", longest)
                self.assertEqual(code, 0, err)
                shortest = self.write("too-long.ini", line(198, end))
                self.check_bad(["profile", "--track", shortest], shortest, "line 2:",
                               "line too long (at most 197 characters)")
        # the last line, without a line break
        last = self.write("too-long-last.ini", "[track]\n; " + "x" * 196)
        self.check_bad(["profile", "--track", last], last, "line 2:", "at most 197")

    def test_indented_line_continues_no_value(self):
        # inih read the indented line as modulus_MPa's value continued
        trk = self.write("indented.ini", "[track]\nmodulus_MPa = 30\n  rail = UIC60\n")
        self.check_bad(["profile", "--track", trk], trk, "line 3:", "indented line",
                       "'modulus_MPa'")


if __name__ == "__main__":
    sys.exit(cli.main())
