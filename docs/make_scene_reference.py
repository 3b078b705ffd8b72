#!/usr/bin/python3
"""Writes docs/scene-reference.md from proto/landslide/v1/scenario.proto and its comments.

The schema is the single source of truth; this page is derived from it, and a test
(tests/docs) fails when the committed page is out of date. Run after editing the proto:
    /usr/bin/python3 docs/make_scene_reference.py
"""
import os
import subprocess
import sys
import tempfile

from google.protobuf import descriptor_pb2

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PROTO = "landslide/v1/scenario.proto"

TYPE_NAMES = {
    descriptor_pb2.FieldDescriptorProto.TYPE_DOUBLE: "number",
    descriptor_pb2.FieldDescriptorProto.TYPE_FLOAT: "number",
    descriptor_pb2.FieldDescriptorProto.TYPE_INT32: "integer",
    descriptor_pb2.FieldDescriptorProto.TYPE_INT64: "integer",
    descriptor_pb2.FieldDescriptorProto.TYPE_UINT32: "integer",
    descriptor_pb2.FieldDescriptorProto.TYPE_UINT64: "integer",
    descriptor_pb2.FieldDescriptorProto.TYPE_BOOL: "true/false",
    descriptor_pb2.FieldDescriptorProto.TYPE_STRING: "string",
}


def load_file():
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "set.pb")
        subprocess.run(["protoc", "-I", os.path.join(ROOT, "proto"), "--include_source_info",
                        "--descriptor_set_out=" + out, PROTO], check=True)
        fds = descriptor_pb2.FileDescriptorSet()
        with open(out, "rb") as f:
            fds.ParseFromString(f.read())
    return fds.file[0]


def comments(file_proto):
    """Maps a source-code-info path (tuple) to its leading comment."""
    out = {}
    for loc in file_proto.source_code_info.location:
        text = (loc.leading_comments or loc.trailing_comments).strip()
        if text:
            out[tuple(loc.path)] = " ".join(line.strip() for line in text.splitlines())
    return out


def type_label(field):
    if field.type in (field.TYPE_MESSAGE, field.TYPE_ENUM):
        name = field.type_name.split(".")[-1]
        label = "[{0}](#{1})".format(name, name.lower())
    else:
        label = TYPE_NAMES.get(field.type, "?")
    if field.label == field.LABEL_REPEATED:
        label = "list of " + label
    return label


def render(file_proto):
    notes = comments(file_proto)
    lines = ["# Scene-file reference", "",
             "Generated from `proto/landslide/v1/scenario.proto` by `docs/make_scene_reference.py`; "
             "do not edit by hand.", "",
             "A scene file is YAML whose structure is the protobuf JSON mapping of `Scenario`. Field names "
             "are written as below (lowerCamelCase is accepted too); enum values by their full names "
             "(the C++ tools also take the short form after the prefix, in any case). SI units, angles in "
             "degrees. `oneof` groups list alternatives: give at most one of them.", ""]

    def message(msg, path, prefix=""):
        name = prefix + msg.name
        lines.extend(["## " + name, ""])
        if notes.get(path):
            lines.extend([notes[path], ""])
        lines.extend(["| field | type | meaning |", "|---|---|---|"])
        for i, f in enumerate(msg.field):
            note = notes.get(path + (2, i), "").replace("|", "\\|")
            if f.HasField("oneof_index") and not f.proto3_optional:
                note = "(one of `{0}`) ".format(msg.oneof_decl[f.oneof_index].name) + note
            lines.append("| `{0}` | {1} | {2} |".format(f.name, type_label(f), note))
        lines.append("")
        for j, nested in enumerate(msg.nested_type):
            message(nested, path + (3, j), name + ".")
        for j, e in enumerate(msg.enum_type):
            enum(e, path + (4, j))

    def enum(e, path):
        lines.extend(["## " + e.name, "", "| value | meaning |", "|---|---|"])
        for i, v in enumerate(e.value):
            lines.append("| `{0}` | {1} |".format(v.name, notes.get(path + (2, i), "").replace("|", "\\|")))
        lines.append("")

    # Scenario first, then the rest in file order.
    order = sorted(range(len(file_proto.message_type)), key=lambda i: file_proto.message_type[i].name != "Scenario")
    for i in order:
        message(file_proto.message_type[i], (4, i))
    for i, e in enumerate(file_proto.enum_type):
        enum(e, (5, i))
    return "\n".join(lines).rstrip() + "\n"


def main():
    text = render(load_file())
    target = os.path.join(ROOT, "docs", "scene-reference.md")
    if len(sys.argv) > 1 and sys.argv[1] == "--check":
        with open(target) as f:
            if f.read() != text:
                sys.exit("docs/scene-reference.md is out of date: run /usr/bin/python3 docs/make_scene_reference.py")
        return
    with open(target, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
