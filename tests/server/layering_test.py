#!/usr/bin/env python3
"""The layering check (scripts/check_layers.py): the real tree passes, and a
copy of the table over a small planted tree fails on each kind of forbidden
include (an upward edge, a relative include in server/, a server header from
the engine, a controller's header from tuning/, tlc including a baseline)
while the allowed edges pass."""
import pathlib
import shutil
import subprocess
import sys
import tempfile

root = pathlib.Path(sys.argv[1]).resolve()
checker = root / "scripts" / "check_layers.py"


def run(tree, references=False):
    flags = [] if references else ["--no-references"]
    p = subprocess.run([sys.executable, str(checker), "--root", str(tree)] + flags, capture_output=True, text=True)
    return p.returncode, p.stderr


def expect(cond, what):
    if not cond:
        print("FAIL:", what)
        sys.exit(1)


code, err = run(root, references=True)
expect(code == 0, f"the repository's own includes and the document's references pass the check, got {code}: {err}")

with tempfile.TemporaryDirectory() as tmp:
    tree = pathlib.Path(tmp)
    (tree / "docs").mkdir()
    shutil.copy(root / "docs" / "architecture.md", tree / "docs" / "architecture.md")

    def write(rel, text):
        path = tree / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)

    write("engine/types.h", "#pragma once\n")
    write("engine/sim.cpp", '#include "types.h"\n')
    write("server/codec/json_io.h", '#pragma once\n#include "engine/types.h"\n')
    write("server/http/errors.h", '#pragma once\n#include "server/codec/json_io.h"\n')
    write("server/cli/main.cpp", '#include "server/http/errors.h"\n#include "server/codec/json_io.h"\n')
    code, err = run(tree)
    expect(code == 0, f"downward and same-layer includes pass, got {code}: {err}")

    write("server/codec/csv_export.cpp", '#include "server/codec/json_io.h"\n#include "server/http/errors.h"\n')
    code, err = run(tree)
    expect(code == 1, "codec including http fails the check")
    expect("server/codec/csv_export.cpp:2: server/codec may not include server/http/errors.h (server/http)" in err,
           f"the error names the file, the line and the layers: {err}")
    (tree / "server/codec/csv_export.cpp").unlink()

    write("server/store/rows.cpp", '#include "server/http/routes/routes.h"\n')
    write("server/http/routes/routes.h", '#pragma once\n#include "server/http/errors.h"\n')
    code, err = run(tree)
    expect(code == 1 and "server/store may not include server/http/routes/routes.h" in err,
           f"store including a route fails: {err}")
    (tree / "server/store/rows.cpp").unlink()

    write("server/codec/run_request.cpp", '#include "json_io.h"\n')
    code, err = run(tree)
    expect(code == 1 and 'write the include from the repository root: "server/codec/json_io.h"' in err,
           f"a relative include in server/ fails: {err}")
    (tree / "server/codec/run_request.cpp").unlink()

    write("engine/leak.cpp", '#include "../server/codec/json_io.h"\n')
    code, err = run(tree)
    expect(code == 1 and "engine may not include ../server/codec/json_io.h (server/codec)" in err,
           f"the engine including server/ fails: {err}")
    (tree / "engine/leak.cpp").unlink()

    # The tuner knows controllers only through the registry: a controller's own header is refused.
    write("engine/controller_registry.h", '#pragma once\n#include "tlc/tuning_rules.h"\n')
    write("engine/tlc/tuning_rules.h", '#pragma once\n#include "../types.h"\n')
    write("engine/controllers/pid.h", '#pragma once\n#include "../types.h"\n')
    write("tuning/search_space.cpp", '#include "engine/controller_registry.h"\n')
    code, err = run(tree)
    expect(code == 0, f"tuning including the registry passes, and the registry its controllers: {err}")
    for header, layer in (("engine/tlc/tuning_rules.h", "engine/tlc"), ("engine/controllers/pid.h", "engine/controllers")):
        write("tuning/search_space.cpp", f'#include "engine/controller_registry.h"\n#include "{header}"\n')
        code, err = run(tree)
        expect(code == 1 and f"tuning/search_space.cpp:2: tuning may not include {header} ({layer})" in err,
               f"tuning including a controller's header fails: {err}")
    (tree / "tuning/search_space.cpp").unlink()

    # The baselines derive their gains from tlc's defaults: controllers include tlc, never the reverse.
    write("engine/controllers/bandwidth_rule.cpp", '#include "../tlc/tuning_rules.h"\n')
    code, err = run(tree)
    expect(code == 0, f"engine/controllers including engine/tlc passes: {err}")
    write("engine/tlc/tlc_controller.h", '#pragma once\n#include "../controllers/pid.h"\n')
    code, err = run(tree)
    expect(code == 1 and "engine/tlc/tlc_controller.h:2: engine/tlc may not include ../controllers/pid.h "
           "(engine/controllers)" in err, f"engine/tlc including engine/controllers fails: {err}")
    (tree / "engine/tlc/tlc_controller.h").unlink()
    (tree / "engine/controllers/bandwidth_rule.cpp").unlink()

    code, err = run(tree)
    expect(code == 0, f"the tree passes again once the planted includes are gone: {err}")

# The walk-through of docs/architecture.md names files and functions that exist.
with tempfile.TemporaryDirectory() as tmp:
    tree = pathlib.Path(tmp)
    (tree / "docs").mkdir()
    (tree / "engine").mkdir()
    (tree / "engine/simulator.cpp").write_text("SimResult Simulate() {}\n")
    head = "## Allowed includes\n\n| folder | may include |\n| --- | --- |\n| `engine` | |\n\n## One request\n\n"
    (tree / "docs" / "architecture.md").write_text(head + "1. `engine/simulator.cpp`: `Simulate` steps.\n")
    code, err = run(tree, references=True)
    expect(code == 0, f"a reference to a file holding the function passes: {err}")
    (tree / "docs" / "architecture.md").write_text(head + "1. `engine/simulator.cpp`: `Step` steps.\n")
    code, err = run(tree, references=True)
    expect(code == 1 and "names Step in engine/simulator.cpp, which does not hold it" in err,
           f"a function the named file does not hold fails: {err}")
    (tree / "docs" / "architecture.md").write_text(head + "1. `engine/stepper.cpp`: `Simulate` steps.\n")
    code, err = run(tree, references=True)
    expect(code == 1 and "names engine/stepper.cpp, which does not exist" in err, f"a missing file fails: {err}")

print("layering: the real tree passes; each planted forbidden include and stale reference fails")
