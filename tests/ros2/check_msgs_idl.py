#!/usr/bin/env python3
"""Holds idl/ros2/saycan_msgs.idl to ros2/saycan_msgs/msg/*.msg: one struct NAME_ in module
saycan_msgs::msg::dds_ per NAME.msg, the same fields in the same order, each of the IDL type
rosidl maps its .msg type to, no keys; and every .msg file listed in the package's
rosidl_generate_interfaces.

    check_msgs_idl.py PACKAGE_DIR IDL_FILE
"""
import pathlib
import re
import sys

# rosidl's mapping of .msg primitive types to the IDL types of the DDS wire.
PRIMITIVES = {
    "bool": "boolean", "byte": "octet", "char": "uint8", "float32": "float", "float64": "double",
    "int8": "int8", "uint8": "uint8", "int16": "short", "uint16": "unsigned short",
    "int32": "long", "uint32": "unsigned long", "int64": "long long", "uint64": "unsigned long long",
    "string": "string",
}


def idl_type(msg_type, package):
    if msg_type.endswith("[]"):
        return f"sequence<{idl_type(msg_type[:-2], package)}>"
    if msg_type in PRIMITIVES:
        return PRIMITIVES[msg_type]
    if not re.fullmatch(r"[A-Z][A-Za-z0-9]*", msg_type):
        raise ValueError(f"type '{msg_type}' is neither a primitive, an unbounded array nor a message of {package}")
    return f"{package}::msg::dds_::{msg_type}_"


def msg_fields(path):
    fields = []
    for number, line in enumerate(path.read_text().splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        parts = line.split()
        if len(parts) != 2 or "=" in line:
            raise ValueError(f"{path.name}:{number}: expected 'TYPE name', found '{line}'")
        fields.append((parts[1], parts[0]))
    return fields


def idl_structs(text):
    text = re.sub(r"//[^\n]*", "", text)
    if "@key" in text:
        raise ValueError("the IDL holds a key; ROS 2 types are keyless")
    structs = {}
    for name, body in re.findall(r"struct\s+(\w+)\s*\{(.*?)\};", text, re.S):
        fields = []
        for declaration in filter(None, (d.strip() for d in body.split(";"))):
            type_, field = declaration.rsplit(None, 1)
            fields.append((field, " ".join(type_.split())))
        structs[name] = fields
    return structs


def check(package_dir, idl_path):
    package = "saycan_msgs"
    problems = []
    idl = idl_path.read_text()
    if not re.search(rf"module\s+{package}\s*\{{\s*module\s+msg\s*\{{\s*module\s+dds_\s*\{{", idl):
        problems.append(f"{idl_path.name} does not open module {package}::msg::dds_")
    structs = idl_structs(idl)
    msgs = sorted((package_dir / "msg").glob("*.msg"))
    listed = set(re.findall(r'"msg/(\w+)\.msg"', (package_dir / "CMakeLists.txt").read_text()))
    for path in msgs:
        name = path.stem
        if name not in listed:
            problems.append(f"{path.name} is not in rosidl_generate_interfaces")
        if f"{name}_" not in structs:
            problems.append(f"{path.name} has no struct {name}_ in {idl_path.name}")
            continue
        expected = [(field, idl_type(t, package)) for field, t in msg_fields(path)]
        actual = structs.pop(f"{name}_")
        if expected != actual:
            problems.append(f"{name}_ differs from {path.name}:\n  .msg gives {expected}\n  IDL has    {actual}")
    for name in structs:
        problems.append(f"struct {name} has no .msg file")
    return problems


def main():
    package_dir, idl_path = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    try:
        problems = check(package_dir, idl_path)
    except (OSError, ValueError) as e:
        problems = [str(e)]
    for p in problems:
        print(p, file=sys.stderr)
    if not problems:
        print(f"{idl_path.name} agrees with the {len(list((package_dir / 'msg').glob('*.msg')))} .msg files")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
