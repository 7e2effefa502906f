id: syn-3913
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2160
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2160
nodes:
- {id: 0, label: BODY_LEGS, length: 0.2002021482071218, volume: 0.49484398017945624,
  height: 0.5055859553123575}
- {id: 1, label: ARM_A, length: 0.20398228651373246, volume: 0.10499531270925402,
  height: 0.8385772913816689}
- {id: 2, label: BODY, length: 0.0236335964057468, volume: 0.03066827373777956, height: 0.7151162790697675}
- {id: 3, label: HEAD, length: 0.08285766878062337, volume: 0.11691442346323824, height: 0.8197674418604651}
- {id: 4, label: LEG_A, length: 0.16534058690629067, volume: 0.08932636935851077,
  height: 0.1325331332833208}
- {id: 5, label: LEG_B, length: 0.16213594771654205, volume: 0.09280835676978705,
  height: 0.14167334937182574}
- {id: 6, label: ARM_B, length: 0.16184776546994287, volume: 0.07044328378197401,
  height: 0.8367786391042207}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
