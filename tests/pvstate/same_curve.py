"""Two extracted curves hold the same points (ctest: a frame in pieces reads as the whole frame).

  same_curve.py A.csv B.csv

Compares the data lines (those not starting with '#'; the comments name the run and its frame file, which
differ) and fails naming the first line that differs, or a file without data lines.
"""
import sys


def data_lines(path):
    with open(path) as f:
        return [line.rstrip("\n") for line in f if not line.startswith("#")]


def main():
    a, b = sys.argv[1], sys.argv[2]
    la, lb = data_lines(a), data_lines(b)
    if not la:
        sys.exit("same_curve: %s holds no data lines" % a)
    for k, (x, y) in enumerate(zip(la, lb)):
        if x != y:
            sys.exit("same_curve: data line %d differs:\n  %s: %s\n  %s: %s" % (k + 1, a, x, b, y))
    if len(la) != len(lb):
        sys.exit("same_curve: %s has %d data lines, %s %d" % (a, len(la), b, len(lb)))
    print("same_curve: %d data lines identical" % len(la))


if __name__ == "__main__":
    main()
