// A checker for the subset of JSON Schema (draft 2020-12) that docs/manifest.schema.json uses. No validator is
// installed; an unknown keyword throws, so the schema cannot silently lean on something this checker ignores.

type Schema = { [keyword: string]: unknown } | boolean;

const ANNOTATIONS = new Set(["$schema", "$id", "$defs", "$comment", "title", "description"]);
const KEYWORDS = new Set([
  "type",
  "required",
  "properties",
  "additionalProperties",
  "enum",
  "const",
  "items",
  "minimum",
  "exclusiveMinimum",
  "minItems",
  "pattern",
  "$ref",
]);

function typeOf(value: unknown): string[] {
  if (value === null) return ["null"];
  if (Array.isArray(value)) return ["array"];
  if (typeof value === "number") return Number.isInteger(value) ? ["integer", "number"] : ["number"];
  return [typeof value];
}

function resolveRef(root: Schema, ref: string): Schema {
  if (!ref.startsWith("#/")) throw new Error(`schema-check: only local $refs are supported, got ${ref}`);
  let node: unknown = root;
  for (const part of ref.slice(2).split("/")) node = (node as Record<string, unknown>)[part];
  if (node === undefined) throw new Error(`schema-check: $ref ${ref} points nowhere`);
  return node as Schema;
}

function isObject(value: unknown): value is Record<string, unknown> {
  return typeof value === "object" && value !== null && !Array.isArray(value);
}

/** Returns one message per violation, each with the JSON path of the value at fault; [] when valid. */
export function checkSchema(schema: Schema, value: unknown, root: Schema = schema, path = "$"): string[] {
  if (schema === true) return [];
  if (schema === false) return [`${path}: not allowed`];
  for (const keyword of Object.keys(schema)) {
    if (!KEYWORDS.has(keyword) && !ANNOTATIONS.has(keyword))
      throw new Error(`schema-check: unsupported keyword ${keyword}`);
  }
  const errors: string[] = [];
  if (schema.$ref !== undefined) errors.push(...checkSchema(resolveRef(root, String(schema.$ref)), value, root, path));
  if (schema.type !== undefined) {
    const allowed = Array.isArray(schema.type) ? schema.type : [schema.type];
    if (!typeOf(value).some((type) => allowed.includes(type))) errors.push(`${path}: is not ${allowed.join(" or ")}`);
  }
  if ("const" in schema && JSON.stringify(value) !== JSON.stringify(schema.const)) {
    errors.push(`${path}: is not ${JSON.stringify(schema.const)}`);
  }
  if (Array.isArray(schema.enum) && !schema.enum.some((item) => JSON.stringify(item) === JSON.stringify(value))) {
    errors.push(`${path}: is not one of ${JSON.stringify(schema.enum)}`);
  }
  if (typeof value === "number") {
    if (typeof schema.minimum === "number" && value < schema.minimum) errors.push(`${path}: below ${schema.minimum}`);
    if (typeof schema.exclusiveMinimum === "number" && value <= schema.exclusiveMinimum) {
      errors.push(`${path}: not above ${schema.exclusiveMinimum}`);
    }
  }
  if (typeof value === "string" && typeof schema.pattern === "string" && !new RegExp(schema.pattern, "u").test(value)) {
    errors.push(`${path}: does not match ${schema.pattern}`);
  }
  if (Array.isArray(value)) {
    if (typeof schema.minItems === "number" && value.length < schema.minItems)
      errors.push(`${path}: fewer than ${schema.minItems} items`);
    if (schema.items !== undefined) {
      value.forEach((item, i) => errors.push(...checkSchema(schema.items as Schema, item, root, `${path}[${i}]`)));
    }
  }
  if (isObject(value)) errors.push(...checkObject(schema, value, root, path));
  return errors;
}

function checkObject(
  schema: Record<string, unknown>,
  value: Record<string, unknown>,
  root: Schema,
  path: string,
): string[] {
  const errors: string[] = [];
  const properties = (schema.properties ?? {}) as Record<string, Schema>;
  if (Array.isArray(schema.required)) {
    for (const key of schema.required) if (!(key in value)) errors.push(`${path}: missing "${key}"`);
  }
  for (const [key, item] of Object.entries(value)) {
    if (key in properties) errors.push(...checkSchema(properties[key], item, root, `${path}.${key}`));
    else if (schema.additionalProperties !== undefined) {
      errors.push(...checkSchema(schema.additionalProperties as Schema, item, root, `${path}.${key}`));
    }
  }
  return errors;
}
