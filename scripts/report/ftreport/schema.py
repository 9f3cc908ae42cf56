"""A small JSON Schema validator (the subset docs/report-schema.json uses).

Supported keywords: type (string or list), properties, required,
additionalProperties (bool or schema), items, enum, const, minItems, maxItems,
minimum, maximum, exclusiveMinimum, minLength, pattern, anyOf, oneOf, $ref to
"#/$defs/<name>".  Unknown keywords are an error (so a typo in the schema is
noticed instead of silently accepting everything).
"""
from __future__ import annotations

import math
import re

_KNOWN = {"$schema", "$id", "$defs", "title", "description", "type", "properties",
          "required", "additionalProperties", "items", "enum", "const", "minItems",
          "maxItems", "minimum", "maximum", "exclusiveMinimum", "minLength", "pattern",
          "anyOf", "oneOf", "$ref", "examples", "default"}

_TYPES = {
    "object": lambda v: isinstance(v, dict),
    "array": lambda v: isinstance(v, list),
    "string": lambda v: isinstance(v, str),
    "boolean": lambda v: isinstance(v, bool),
    "null": lambda v: v is None,
    "integer": lambda v: isinstance(v, int) and not isinstance(v, bool),
    "number": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool)
    and math.isfinite(v),
}


class SchemaError(Exception):
    pass


def validate(instance, schema, root=None, path="$") -> list:
    """A list of error strings (empty when the instance is valid)."""
    root = root if root is not None else schema
    errors = []
    unknown = set(schema) - _KNOWN
    if unknown:
        raise SchemaError("%s: unsupported schema keywords %s" % (path, sorted(unknown)))
    if "$ref" in schema:
        ref = schema["$ref"]
        if not ref.startswith("#/$defs/"):
            raise SchemaError("unsupported $ref %r" % ref)
        target = root.get("$defs", {}).get(ref[len("#/$defs/"):])
        if target is None:
            raise SchemaError("unresolved $ref %r" % ref)
        errors += validate(instance, target, root, path)
    if "type" in schema:
        types = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        if not any(_TYPES[t](instance) for t in types):
            errors.append("%s: expected %s, got %s" % (path, "|".join(types), _tname(instance)))
            return errors
    if "const" in schema and instance != schema["const"]:
        errors.append("%s: expected %r, got %r" % (path, schema["const"], instance))
    if "enum" in schema and instance not in schema["enum"]:
        errors.append("%s: %r is not one of %s" % (path, instance, schema["enum"]))
    if isinstance(instance, str):
        if len(instance) < schema.get("minLength", 0):
            errors.append("%s: string shorter than %d" % (path, schema["minLength"]))
        if "pattern" in schema and not re.search(schema["pattern"], instance):
            errors.append("%s: %r does not match /%s/" % (path, instance, schema["pattern"]))
    if _TYPES["number"](instance):
        if "minimum" in schema and instance < schema["minimum"]:
            errors.append("%s: %r < minimum %r" % (path, instance, schema["minimum"]))
        if "maximum" in schema and instance > schema["maximum"]:
            errors.append("%s: %r > maximum %r" % (path, instance, schema["maximum"]))
        if "exclusiveMinimum" in schema and instance <= schema["exclusiveMinimum"]:
            errors.append("%s: %r <= exclusiveMinimum %r" % (path, instance, schema["exclusiveMinimum"]))
    if isinstance(instance, list):
        if len(instance) < schema.get("minItems", 0):
            errors.append("%s: fewer than %d items" % (path, schema["minItems"]))
        if "maxItems" in schema and len(instance) > schema["maxItems"]:
            errors.append("%s: more than %d items" % (path, schema["maxItems"]))
        if "items" in schema:
            for i, item in enumerate(instance):
                errors += validate(item, schema["items"], root, "%s[%d]" % (path, i))
    if isinstance(instance, dict):
        for key in schema.get("required", []):
            if key not in instance:
                errors.append("%s: missing required key %r" % (path, key))
        props = schema.get("properties", {})
        for key, value in instance.items():
            if key in props:
                errors += validate(value, props[key], root, "%s.%s" % (path, key))
            else:
                extra = schema.get("additionalProperties", True)
                if extra is False:
                    errors.append("%s: unexpected key %r" % (path, key))
                elif isinstance(extra, dict):
                    errors += validate(value, extra, root, "%s.%s" % (path, key))
    for kw in ("anyOf", "oneOf"):
        if kw in schema:
            results = [validate(instance, s, root, path) for s in schema[kw]]
            n_ok = sum(1 for r in results if not r)
            if kw == "anyOf" and n_ok == 0:
                errors.append("%s: matches none of anyOf (%s)" % (
                    path, "; ".join(r[0] for r in results if r)))
            if kw == "oneOf" and n_ok != 1:
                errors.append("%s: matches %d of oneOf, expected exactly 1" % (path, n_ok))
    return errors


def _tname(v):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "boolean"
    if isinstance(v, float) and not math.isfinite(v):
        return "non-finite number"
    return {dict: "object", list: "array", str: "string", int: "integer", float: "number"}.get(
        type(v), type(v).__name__)
