// Validates Foxglove JSON messages against @foxglove/schemas' JSON Schemas (ajv).
// Input (stdin): one message per line, "<schemaName>\t<json>". Output: one JSON object
// {checked, failures: [{line, schema, error}]}; exit 1 if any message fails or is unknown.
import { readFileSync } from "node:fs";
import Ajv from "ajv";
import * as schemas from "@foxglove/schemas/jsonschema.js";

const ajv = new Ajv({ strict: false, allErrors: true });
const validators = new Map();
function validatorOf(name) {
  if (!validators.has(name)) {
    const short = name.replace(/^foxglove\./, "");
    const schema = schemas[short];
    validators.set(name, schema ? ajv.compile(schema) : null);
  }
  return validators.get(name);
}

const failures = [];
let checked = 0;
readFileSync(0, "utf8").split("\n").forEach((line, index) => {
  if (!line.trim()) return;
  const tab = line.indexOf("\t");
  const name = line.slice(0, tab);
  const validate = validatorOf(name);
  checked += 1;
  if (!validate) {
    failures.push({ line: index + 1, schema: name, error: "no such schema in @foxglove/schemas" });
    return;
  }
  if (!validate(JSON.parse(line.slice(tab + 1)))) {
    failures.push({ line: index + 1, schema: name, error: ajv.errorsText(validate.errors) });
  }
});
console.log(JSON.stringify({ checked, failures }));
process.exit(failures.length ? 1 : 0);
