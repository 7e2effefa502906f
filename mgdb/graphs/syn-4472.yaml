id: syn-4472
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 555
nodes:
- {id: 0, label: ARM_B, length: 0.17369479905138618, volume: 0.10506798516687268,
  height: 0.743867243867244}
- {id: 1, label: LEG_B, length: 0.18875158175946122, volume: 0.13544057919830477,
  height: 0.22222222222222215}
- {id: 2, label: HEAD, length: 0.10171195946166942, volume: 0.1491259049973512, height: 0.8968253968253967}
- {id: 3, label: UNLABELED, length: 0.019471011788288323, volume: 0.008122903054917887,
  height: 0.7777777777777778}
- {id: 4, label: BODY_LEGS, length: 0.15420467774310267, volume: 0.36270527988698564,
  height: 0.5952380952380952}
- {id: 5, label: LEG_A, length: 0.2008152979810945, volume: 0.13129083524633586, height: 0.21428571428571425}
- {id: 6, label: ARM_A, length: 0.16135067221499763, volume: 0.10824651244923186,
  height: 0.7373737373737376}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
