#!/usr/bin/env python3
"""A class's submissions as Moodle's "Download all submissions" zip gives
them, for `lightlab grade` (tests/cli/grade.sh, bench/run.sh).

  make_class.py test ROOT ZIP     the test class: accents, nested and renamed
                                  files, a zip inside a folder, an empty
                                  submission, two identical ones, an endless
                                  loop, a compile error, each hostile entry
  make_class.py bench ROOT ZIP N  N students: correct solutions, each known
                                  mistake, compile errors, endless loops

ROOT is the source tree (its tests/data/exercise/ folders are the shaders).
"""
import io
import os
import sys
import zipfile

SUFFIX = "_assignsubmission_file_"


def shaders(root, name):
    """The two files of tests/data/exercise/NAME (or the exercise's solution)."""
    d = (os.path.join(root, "exercises", "solutions", "lights") if name == "solution"
         else os.path.join(root, "tests", "data", "exercise", name))
    with open(os.path.join(d, "lights.vert"), "rb") as v, open(os.path.join(d, "lights.frag"), "rb") as f:
        return v.read(), f.read()


def folder(student, number):
    return f"{student}_{number}{SUFFIX}/"


def add(z, path, data, mode=None):
    info = zipfile.ZipInfo(path, date_time=(2026, 12, 1, 12, 0, 0))
    info.compress_type = zipfile.ZIP_DEFLATED
    if mode is not None:
        info.external_attr = mode << 16
    z.writestr(info, data)


def inner_zip(files):
    """A zip in memory: {name: bytes}."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        for name, data in files.items():
            add(z, name, data)
    return buf.getvalue()


def test_class(root, out):
    sol_v, sol_f = shaders(root, "solution")
    vec3_v, vec3_f = shaders(root, "correct_vec3")
    with zipfile.ZipFile(out, "w") as z:
        # A correct solution, as the sheet names it.
        d = folder("Kovács Éva", 100001)
        add(z, d + "lights.vert", sol_v)
        add(z, d + "lights.frag", sol_f)
        # Nested and renamed, correct (another formulation).
        v, f = shaders(root, "correct_max")
        d = folder("Nagy Péter", 100002)
        add(z, d + "labor8/src/Lights.VERT", v)
        add(z, d + "labor8/src/Lights.frag", f)
        add(z, d + "labor8/screenshot.txt", b"see the picture\n")
        # Renamed by a browser's download ("lights (1).frag"): a vertex mistake.
        v, f = shaders(root, "mistake_normal_with_world")
        d = folder("Szabó Anna", 100003)
        add(z, d + "lights (1).vert", v)
        add(z, d + "lights (1).frag", f)
        # The files zipped again inside the folder: no specular yet.
        v, f = shaders(root, "mistake_no_specular")
        add(z, folder("Tóth Gábor", 100004) + "beadando.zip", inner_zip({"lights.vert": v, "lights.frag": f}))
        # An empty submission: nothing to check.
        add(z, folder("Üres Ödön", 100005) + "readme.txt", b"I could not finish\n")
        # Two identical submissions: the same text with other comments and spacing.
        add(z, folder("Fekete Zsófia", 100006) + "lights.vert", vec3_v)
        add(z, folder("Fekete Zsófia", 100006) + "lights.frag", vec3_f)
        add(z, folder("Fehér Zoltán", 100007) + "lights.vert", b"// my own work\n" + vec3_v.replace(b";", b" ;"))
        add(z, folder("Fehér Zoltán", 100007) + "lights.frag", vec3_f.replace(b"\n", b"\r\n  "))
        # An endless loop: stopped by the time limit, that student only.
        v, f = shaders(root, "endless_loop")
        add(z, folder("Végtelen Vilma", 100008) + "lights.vert", v)
        add(z, folder("Végtelen Vilma", 100008) + "lights.frag", f)
        # A compile error.
        v, f = shaders(root, "compile_error")
        add(z, folder("Hibás Huba", 100009) + "lights.vert", v)
        add(z, folder("Hibás Huba", 100009) + "lights.frag", f)
        # Hostile entries beside a correct pair: each refused, the pair graded.
        d = folder("Rossz Róbert", 100010)
        add(z, d + "lights.vert", sol_v)
        add(z, d + "lights.frag", sol_f)
        add(z, d + "../../escaped.frag", sol_f)
        add(z, "/tmp/lightlab-grade-absolute.vert", sol_v)
        add(z, d + "passwd.frag", b"/etc/passwd", mode=0o120777)  # a symlink entry
        add(z, d + "backup.frag", b"// " + b"x" * (300 << 10))  # a shader over 256 KiB
        add(z, d + "notes.bin", bytes(range(256)))
        # Folders off: the files carry the student's prefix.
        v, f = shaders(root, "mistake_reflect_sign")
        add(z, "Kiss Júlia_100011" + SUFFIX + "lights.vert", v)
        add(z, "Kiss Júlia_100011" + SUFFIX + "lights.frag", f)
        # Two different fragment shaders: which one is meant is not guessed.
        d = folder("Kettős Kata", 100012)
        add(z, d + "lights.vert", sol_v)
        add(z, d + "old/shader.frag", vec3_f)
        add(z, d + "new/phong.frag", sol_f)
        # A zip inside that unpacks to more than 64 MB (300 files of 250 KiB).
        big = {f"part{i}.txt": b"\0" * (250 << 10) for i in range(300)}
        add(z, folder("Bomba Béla", 100013) + "bomb.zip", inner_zip(big))
        add(z, folder("Bomba Béla", 100013) + "lights.vert", sol_v)
        # A zip inside with more than 10,000 entries.
        many = {f"f{i}.txt": b"" for i in range(10001)}
        add(z, folder("Sok Sándor", 100014) + "many.zip", inner_zip(many))
        add(z, folder("Sok Sándor", 100014) + "lights.frag", sol_f)
        # A binary file named as a shader.
        add(z, folder("Bináris Bence", 100015) + "lights.vert", sol_v)
        add(z, folder("Bináris Bence", 100015) + "lights.frag", b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR" + bytes(64))


def bench_class(root, out, n):
    kinds = ["solution", "correct_max", "correct_vec3", "course_conventions", "compile_error", "syntax_error_frag"]
    kinds += sorted(k for k in os.listdir(os.path.join(root, "tests", "data", "exercise")) if k.startswith("mistake_"))
    loops = max(1, n // 100)  # an endless loop now and then: each costs the time limit
    with zipfile.ZipFile(out, "w") as z:
        for i in range(n):
            kind = "endless_loop" if i % (n // loops) == n // loops - 1 else kinds[i % len(kinds)]
            v, f = shaders(root, kind)
            d = folder(f"Student {i:03d}", 200000 + i)
            add(z, d + "lights.vert", v)
            add(z, d + "lights.frag", f)


if __name__ == "__main__":
    if len(sys.argv) >= 4 and sys.argv[1] == "test":
        test_class(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 5 and sys.argv[1] == "bench":
        bench_class(sys.argv[2], sys.argv[3], int(sys.argv[4]))
    else:
        sys.exit(__doc__)
