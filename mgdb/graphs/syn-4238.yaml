id: syn-4238
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.18529825959337734, volume: 0.08359133126934984,
  height: 0.7684279191128506}
- {id: 1, label: HEAD, length: 0.07929724835909138, volume: 0.10874613003095975, height: 0.9038051750380515}
- {id: 2, label: BODY, length: 0.019470175421374455, volume: 0.016253869969040248,
  height: 0.7838660578386606}
- {id: 3, label: LOWBODY, length: 0.1237161782815507, volume: 0.32314241486068107,
  height: 0.6160412944212825}
- {id: 4, label: ARM_A, length: 0.18195582518060519, volume: 0.11416408668730649,
  height: 0.8444227005870841}
- {id: 5, label: LEG_B, length: 0.2024680921150327, volume: 0.17930856553147573, height: 0.2208741030658839}
- {id: 6, label: LEG_A, length: 0.20779422104896822, volume: 0.1747936016511868, height: 0.22616169755573462}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
