"""Entry point of the `catkinpy` console script."""

import sys


def main() -> None:
    from catkinpy.cli.app import run

    sys.exit(run(sys.argv[1:]))


if __name__ == "__main__":
    main()
