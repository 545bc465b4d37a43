#!/usr/bin/env node
// Validates scene files against schema/scene.schema.json with Ajv (JSON Schema draft 2020-12).
// Usage: node tests/schema/validate.mjs [--schema SCHEMA] SCENE.json...
// Prints "ok FILE" or one line per problem, "FILE: POINTER: MESSAGE" (the loader's form,
// docs/scene-format.md §1.4), and exits 1 if any file is invalid. The loader stays the judge:
// the schema cannot express every rule (docs/scene-format.md §1.5).
import { readFileSync } from "node:fs";
import { dirname, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const { default: Ajv2020 } = await import("ajv/dist/2020.js").catch(() => {
    console.error("validate.mjs: Ajv is not installed: run tools/install-deps.sh (npm ci in tests/schema)");
    process.exit(2);
});

export const defaultSchema = resolve(dirname(fileURLToPath(import.meta.url)),
                                     "../../schema/scene.schema.json");

// A validate(document) function for the schema at `path`. Strict: a keyword Ajv does not know
// is an error in the schema, not silently ignored. But a key required in an if need not be
// declared beside it, and an if/then branch need not restate the type its key's own schema
// states (strictRequired, strictTypes off).
export function compile(path = defaultSchema) {
    const ajv = new Ajv2020({ allErrors: true, verbose: true, strict: true, strictRequired: false,
                              strictTypes: false });
    return ajv.compile(JSON.parse(readFileSync(path, "utf8")));
}

// "~" as "~0", "/" as "~1" (RFC 6901), as the loader writes keys.
const token = (key) => String(key).replace(/~/g, "~0").replace(/\//g, "~1");

// Ajv's errors as { pointer, message }: the pointer names the offending key itself (a missing
// or unknown key, like the loader), and the summary errors of if/then, which only say that a
// branch failed, are left out (the branch's own errors are listed).
export function problems(errors) {
    const out = [];
    for (const e of errors ?? []) {
        if (e.keyword === "if") continue;
        let pointer = e.instancePath;
        let message = e.message;
        if (e.keyword === "required" || e.keyword === "dependentRequired") {
            pointer += "/" + token(e.params.missingProperty);
        } else if (e.keyword === "additionalProperties") {
            pointer += "/" + token(e.params.additionalProperty);
            message = `unknown key "${e.params.additionalProperty}"`;
        } else if (e.keyword === "propertyNames") {
            pointer += "/" + token(e.params.propertyName);
        } else if (e.keyword === "enum") {
            message += " " + JSON.stringify(e.params.allowedValues);
        } else if (e.keyword === "not" || e.keyword === "false schema") {
            // A rule of the schema's own ("not" with a description saying which).
            const why = e.parentSchema?.description;
            message = why ? `not allowed here: ${why}` : "not allowed here";
        }
        out.push({ pointer: pointer || "(document root)", message, keyword: e.keyword });
    }
    return out;
}

// { ok, problems, parseError } for one file.
export function validateFile(validate, file) {
    let doc;
    try {
        doc = JSON.parse(readFileSync(file, "utf8"));
    } catch (err) {
        return { ok: false, problems: [], parseError: err.message };
    }
    const ok = validate(doc);
    return { ok, problems: ok ? [] : problems(validate.errors) };
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
    const args = process.argv.slice(2);
    let schema = defaultSchema;
    if (args[0] === "--schema") {
        schema = args[1];
        args.splice(0, 2);
    }
    if (args.length === 0) {
        console.error("usage: node tests/schema/validate.mjs [--schema SCHEMA] SCENE.json...");
        process.exit(2);
    }
    const validate = compile(schema);
    let bad = 0;
    for (const file of args) {
        const r = validateFile(validate, file);
        if (r.ok) {
            console.log(`ok ${file}`);
            continue;
        }
        bad++;
        if (r.parseError) console.log(`${file}: (document root): not JSON: ${r.parseError}`);
        const seen = new Set();
        for (const p of r.problems) {
            const line = `${file}: ${p.pointer}: ${p.message}`;
            if (!seen.has(line)) console.log(line);
            seen.add(line);
        }
    }
    process.exit(bad ? 1 : 0);
}
