id: syn-1443
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.179488892961137, volume: 0.09785815057073231, height: 0.736214605067064}
- {id: 1, label: LEG_B, length: 0.23566603462894975, volume: 0.25702193151212, height: 0.23484559664506288}
- {id: 2, label: BODY, length: 0.08410678815423318, volume: 0.20430934974990378, height: 0.5911282545805207}
- {id: 3, label: HEAD, length: 0.08225138995147871, volume: 0.10183403873284594, height: 0.8760245901639345}
- {id: 4, label: LEG_A, length: 0.23899800134306434, volume: 0.24381172245735536,
  height: 0.23484559664506288}
- {id: 5, label: ARM_A, length: 0.179488892961137, volume: 0.09516480697704244, height: 0.7367113760556383}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
