openapi: 3.1.0
info:
  title: cspace
  version: 0.1.0
  summary: Configuration-space obstacles and collision-free paths for motion planning.
  description: |
    Every request and response body is defined by the JSON Schema (2020-12) files next to this
    document; a test holds every route's answers to them. Every error is RFC 9457
    application/problem+json (problem.schema.json) with JSON Pointers into the request.
    Bodies may also be CBOR (Content-Type application/cbor, RFC 8949; tags refused) or
    MessagePack (application/msgpack, application/x-msgpack or application/vnd.msgpack): the same
    documents and schemas. Answers come in the first of JSON, CBOR or MessagePack that the Accept
    header names (JSON by default); problems are always JSON.
    Limits (server flags): --max-body-mb (16), --max-vertices (500 000 per request, 250 000 per
    polygon), --max-cells (64 M grid cells or voxels), --max-timeout-ms (600 000; default
    timeout 60 000). Mutating scene routes need `Authorization: Bearer <token>` when the server
    runs with --token or CSPACE_TOKEN.
    2D robots and obstacles are Shapes (common.schema.json): polygons, disks, capsules,
    rounded polygons and regions bounded by rings of lines, circular arcs and B-splines
    ({"outer": [{"line": ...}, {"arc": ...}, {"bspline": ...}], "holes": [...]}). A curved shape is replaced by a polygon that contains it, so a C-obstacle
    never lies inside the exact one; the request's "tolerance" bounds how far beyond it may
    reach, and the answer's "curved" member states the bound achieved. With "curves": true,
    /v1/minkowski/2d, /v1/cspace/2d and a 2D scene's cspace also answer the C-obstacles as rings of lines and exact
    arcs ("curves": common.schema.json#/$defs/Curves): a polygon grown by a disk comes back as
    its edges moved out and the arcs about its convex corners, each ring certified to contain
    the exact C-obstacle, within about 2^-43 of the coordinates' magnitude of it. With
    "convolution": {"method": "lsc", ...} (common.schema.json#/$defs/ConvolutionOptions),
    /v1/minkowski/2d also answers the curved part of the two boundaries' convolution by one of
    Lee, Kim & Elber's eight methods, as B-spline control points within the method's estimate
    ("convolution": #/$defs/Convolution; an approximation, not conservative).
servers:
  - url: http://127.0.0.1:8080
components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
  responses:
    Problem:
      description: A problem (400 malformed JSON or bad header, 401, 403 cross-origin, 404, 405 (also a write to a store served --read-only), 409 stale scene version in the body, 412 If-Match not met, 413, 415 multipart or octet-stream where points are not taken, 416 malformed Range, 422 invalid request or geometry or limit, 500 internal, 503 deadline, overload or storage).
      content:
        application/problem+json:
          schema: {$ref: 'problem.schema.json'}
  headers:
    ETag:
      description: The scene's version as a strong entity tag, e.g. "3".
      schema: {type: string}
  parameters:
    IfMatch:
      name: If-Match
      in: header
      description: 'One entity tag ("3") or *: the write happens only if the scene is at that version (or exists); otherwise 412 with the current ETag. A weak tag never matches; a list is refused with 400.'
      schema: {type: string}
    SceneId:
      name: id
      in: path
      required: true
      schema: {type: string}
paths:
  /:
    get:
      summary: The web page (also at /index.html) that draws a scene, its C-obstacles and a path.
      responses:
        '200': {description: OK, content: {text/html: {schema: {type: string}}}}
  /v1/health:
    get:
      summary: Readiness - the version and the scene store's state; 503 while the store does not answer (a load balancer routes around the server).
      responses:
        '200': {description: Ready, content: {application/json: {schema: {$ref: 'health.response.schema.json'}}}}
        '503': {description: The scene store does not answer, content: {application/json: {schema: {$ref: 'health.response.schema.json'}}}}
  /v1/health/live:
    get:
      summary: Liveness - the process answers; the store is not asked.
      responses:
        '200': {description: Alive, content: {application/json: {schema: {$ref: 'health.response.schema.json'}}}}
  /v1/version:
    get:
      summary: The version of this build and every route it answers.
      responses:
        '200': {description: OK, content: {application/json: {schema: {$ref: 'version.response.schema.json'}}}}
  /metrics:
    get:
      summary: Prometheus text exposition (requests by route and status, latency histogram, cache, stored scenes).
      responses:
        '200': {description: OK, content: {text/plain: {schema: {type: string}}}}
  /v1/minkowski/2d:
    post:
      summary: Minkowski sum of two polygons with holes.
      requestBody: {required: true, content: {application/json: {schema: {$ref: 'minkowski2d.request.schema.json'}}}}
      responses:
        '200': {description: The sum, content: {application/json: {schema: {$ref: 'minkowski2d.response.schema.json'}}}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/cspace/2d:
    post:
      summary: Union of obstacle (+) (reference - robot) over 2D obstacles.
      requestBody: {required: true, content: {application/json: {schema: {$ref: 'cspace2d.request.schema.json'}}}}
      responses:
        '200': {description: The C-obstacles, content: {application/json: {schema: {$ref: 'cspace2d.response.schema.json'}}}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/plan/2d:
    post:
      summary: Grid planning over 2D C-obstacles or an occupancy grid.
      requestBody: {required: true, content: {application/json: {schema: {$ref: 'plan2d.request.schema.json'}}}}
      responses:
        '200': {description: The plan, content: {application/json: {schema: {$ref: 'plan2d.response.schema.json'}}}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/cspace/se2:
    post:
      summary: Orientation layers of the C-space of a robot that turns, each conservative for its heading interval.
      requestBody: {required: true, content: {application/json: {schema: {$ref: 'cspacese2.request.schema.json'}}}}
      responses:
        '200': {description: The layers, content: {application/json: {schema: {$ref: 'cspacese2.response.schema.json'}}}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/plan/se2:
    post:
      summary: A path over (x, y, theta) on orientation layers; every motion checked exactly.
      description: Three forms - polygon obstacles, an occupancy grid in cells ("grid"), or a ROS map ("map" - map_server's YAML text and its PGM image in base64) with the robot and poses in world units.
      requestBody: {required: true, content: {application/json: {schema: {$ref: 'planse2.request.schema.json'}}}}
      responses:
        '200': {description: The plan, content: {application/json: {schema: {$ref: 'planse2.response.schema.json'}}}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/minkowski/3d:
    post:
      summary: Minkowski sum of convex polytopes (or of bodies given as convex parts).
      parameters:
        - {name: format, in: query, schema: {enum: [json, obj]}}
      requestBody: {required: true, content: {application/json: {schema: {$ref: 'minkowski3d.request.schema.json'}}}}
      responses:
        '200':
          description: The sum
          content:
            application/json: {schema: {$ref: 'minkowski3d.response.schema.json'}}
            model/obj: {schema: {type: string}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/cspace/3d:
    post:
      summary: The convex C-obstacles obstacle part (+) (reference - robot part).
      parameters:
        - {name: format, in: query, schema: {enum: [json, obj]}}
      requestBody: {required: true, content: {application/json: {schema: {$ref: 'cspace3d.request.schema.json'}}}}
      responses:
        '200':
          description: The C-obstacles
          content:
            application/json: {schema: {$ref: 'cspace3d.response.schema.json'}}
            model/obj: {schema: {type: string}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/plan/3d:
    post:
      summary: Voxel planning over 3D C-obstacles.
      requestBody: {required: true, content: {application/json: {schema: {$ref: 'plan3d.request.schema.json'}}}}
      responses:
        '200': {description: The plan, content: {application/json: {schema: {$ref: 'plan3d.response.schema.json'}}}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/cspace/grid:
    post:
      summary: A C-space grid by volume translation (implicit solids, occupancy or SDF grids; solid, polygon, polytope or voxel robots).
      parameters:
        - {name: format, in: query, schema: {enum: [json, obj, svg]}}
      requestBody: {required: true, content: {application/json: {schema: {$ref: 'cspacegrid.request.schema.json'}}}}
      responses:
        '200':
          description: The grid, (obj, 3D frames) the boundary of its set cells by marching cubes, or (svg) a slice
          content:
            application/json: {schema: {$ref: 'cspacegrid.response.schema.json'}}
            model/obj: {schema: {type: string}}
            image/svg+xml: {schema: {type: string}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/minkowski/implicit:
    post:
      summary: Minkowski sum of two implicit solids on a grid (conservative).
      parameters:
        - {name: format, in: query, schema: {enum: [json, obj, svg]}}
      requestBody: {required: true, content: {application/json: {schema: {$ref: 'minkowskiimplicit.request.schema.json'}}}}
      responses:
        '200':
          description: The grid, (obj, 3D frames) the boundary of its set cells by marching cubes, or (svg) a slice
          content:
            application/json: {schema: {$ref: 'minkowskiimplicit.response.schema.json'}}
            model/obj: {schema: {type: string}}
            image/svg+xml: {schema: {type: string}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/scenes:
    get:
      summary: Stored scenes, oldest first.
      parameters:
        - {name: offset, in: query, schema: {type: integer, minimum: 0, default: 0}}
        - {name: limit, in: query, schema: {type: integer, minimum: 1, maximum: 1000, default: 50}}
      responses:
        '200': {description: A page of scenes, content: {application/json: {schema: {$ref: 'scenes.response.schema.json'}}}}
        default: {$ref: '#/components/responses/Problem'}
    post:
      summary: Store a scene (acknowledged once durable).
      security: [{bearer: []}, {}]
      requestBody: {required: true, content: {application/json: {schema: {$ref: 'scene.request.schema.json'}}}}
      responses:
        '201': {description: Stored; Location names it, content: {application/json: {schema: {$ref: 'scene.response.schema.json'}}}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/scenes/{id}:
    parameters: [{$ref: '#/components/parameters/SceneId'}]
    get:
      summary: A scene with its obstacles; its ETag is its version.
      parameters:
        - {name: If-None-Match, in: header, description: 'entity tags ("3", W/"3") or *; the current one answers 304', schema: {type: string}}
      responses:
        '200': {description: The scene, headers: {ETag: {$ref: '#/components/headers/ETag'}}, content: {application/json: {schema: {$ref: 'scene.response.schema.json'}}}}
        '304': {description: Not modified (If-None-Match named the current version), headers: {ETag: {$ref: '#/components/headers/ETag'}}}
        default: {$ref: '#/components/responses/Problem'}
    put:
      summary: Replace a scene (its version increments by one; its cached C-spaces are dropped). If-Match or the body's version makes it conditional.
      security: [{bearer: []}, {}]
      parameters:
        - {$ref: '#/components/parameters/IfMatch'}
      requestBody: {required: true, content: {application/json: {schema: {$ref: 'scene.request.schema.json'}}}}
      responses:
        '200': {description: Replaced, headers: {ETag: {$ref: '#/components/headers/ETag'}}, content: {application/json: {schema: {$ref: 'scene.response.schema.json'}}}}
        '409': {description: The body's version is not the scene's (another write came first); ETag names the current one, content: {application/problem+json: {schema: {$ref: 'problem.schema.json'}}}}
        '412': {description: If-Match does not name the scene's version, or names * and there is no scene; ETag names the current one, content: {application/problem+json: {schema: {$ref: 'problem.schema.json'}}}}
        default: {$ref: '#/components/responses/Problem'}
    delete:
      summary: Delete a scene; If-Match makes it conditional.
      security: [{bearer: []}, {}]
      parameters:
        - {$ref: '#/components/parameters/IfMatch'}
      responses:
        '204': {description: Deleted}
        '412': {description: If-Match does not name the scene's version, content: {application/problem+json: {schema: {$ref: 'problem.schema.json'}}}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/scenes/{id}/render.svg:
    parameters: [{$ref: '#/components/parameters/SceneId'}]
    get:
      summary: A picture of a 2D scene, its C-obstacles for a robot and a path.
      parameters:
        - {name: robot, in: query, description: 'URL-encoded JSON polygon', schema: {type: string}}
        - {name: reference, in: query, description: 'URL-encoded JSON point [x, y]', schema: {type: string}}
        - {name: path, in: query, description: 'URL-encoded JSON array of points', schema: {type: string}}
      responses:
        '200': {description: The picture, content: {image/svg+xml: {schema: {type: string}}}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/scenes/{id}/cspace:
    parameters: [{$ref: '#/components/parameters/SceneId'}]
    post:
      summary: The scene's C-obstacles for a robot (cached per scene version, robot and reference).
      requestBody: {required: true, content: {application/json: {schema: {$ref: 'scene_cspace.request.schema.json'}}}}
      responses:
        '200': {description: The C-obstacles, content: {application/json: {schema: {$ref: 'scene_cspace.response.schema.json'}}}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/scenes/{id}/plan:
    parameters: [{$ref: '#/components/parameters/SceneId'}]
    post:
      summary: Plan on the scene; the body of /v1/plan/2d or /v1/plan/3d without obstacles.
      requestBody:
        required: true
        content:
          application/json:
            schema: {description: 'plan2d.request.schema.json or plan3d.request.schema.json without "obstacles"', type: object}
      responses:
        '200':
          description: The plan (stats also say cache hit or miss)
          content:
            application/json:
              schema: {oneOf: [{$ref: 'plan2d.response.schema.json'}, {$ref: 'plan3d.response.schema.json'}]}
        default: {$ref: '#/components/responses/Problem'}
  /v1/scenes/{id}/plan/se2:
    parameters: [{$ref: '#/components/parameters/SceneId'}]
    post:
      summary: A turning robot's path in a stored 2D scene; the body of /v1/plan/se2 without obstacles, its layers cached.
      requestBody:
        required: true
        content:
          application/json:
            schema: {description: 'planse2.request.schema.json without "obstacles"', type: object}
      responses:
        '200':
          description: The plan (stats also say cache hit or miss)
          content:
            application/json: {schema: {$ref: 'planse2.response.schema.json'}}
        default: {$ref: '#/components/responses/Problem'}
  /v1/scenes/{id}/query:
    parameters: [{$ref: '#/components/parameters/SceneId'}]
    post:
      summary: For each configuration, inside a C-obstacle and distance to the nearest C-obstacle boundary (2D and 3D).
      description: |
        A JSON (CBOR, MessagePack) document, or raw points: an application/octet-stream body of
        N x D little-endian float64 (D the scene's dimension), with shape, robot, reference and
        timeout_ms in the query string, answered as application/octet-stream: the N inside bits
        packed (bit i of byte i / 8, least significant first: numpy packbits(bitorder="little")),
        zero bytes to a multiple of 8, then the N distances as little-endian float64 (+infinity
        when the scene has no C-obstacle). Headers Cspace-Points, Cspace-Cache (hit or miss),
        Cspace-Scene-Version and Cspace-Elapsed-Ms stand for the document's stats. A body whose
        length is not N x D x 8 is a 400 bad-body; a coordinate that is not finite, a 422 naming
        /points/i/k; octet-stream on any other route, a 415.
      parameters:
        - {name: shape, in: query, description: 'raw points only: "N,D"', schema: {type: string, pattern: '^[0-9]+,[23]$'}}
        - {name: robot, in: query, description: 'raw points only: URL-encoded JSON robot, as in the document', schema: {type: string}}
        - {name: reference, in: query, description: 'raw points only: URL-encoded JSON point', schema: {type: string}}
        - {name: timeout_ms, in: query, description: 'raw points only', schema: {type: number, exclusiveMinimum: 0}}
      requestBody:
        required: true
        content:
          application/json: {schema: {$ref: 'scene_query.request.schema.json'}}
          application/octet-stream: {schema: {type: string, contentMediaType: application/octet-stream}}
      responses:
        '200':
          description: The answers
          content:
            application/json: {schema: {$ref: 'scene_query.response.schema.json'}}
            application/octet-stream: {schema: {type: string, contentMediaType: application/octet-stream}}
        default: {$ref: '#/components/responses/Problem'}
