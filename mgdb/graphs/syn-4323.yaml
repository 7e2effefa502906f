id: syn-4323
topology: ARM+BODY+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 720
nodes:
- {id: 0, label: LOWARM_A, length: 0.09285243958587185, volume: 0.05652342237708091,
  height: 0.6633633633633634}
- {id: 1, label: LEG_B, length: 0.25361895949172875, volume: 0.19641244031487934,
  height: 0.2577455504284772}
- {id: 2, label: BODY, length: 0.07408062537053811, volume: 0.17021551167892632, height: 0.6017267267267268}
- {id: 3, label: LEG_A, length: 0.2568077500787896, volume: 0.21641502129307008, height: 0.24607165304839715}
- {id: 4, label: BODY_UPARM, length: 0.06863951343292109, volume: 0.12259646405987869,
  height: 0.7495495495495496}
- {id: 5, label: HEAD_UPARM, length: 0.08751094981618633, volume: 0.13472706155632985,
  height: 0.9115186615186616}
- {id: 6, label: ARM_A, length: 0.1664897622239642, volume: 0.10311007871983481, height: 0.6866666666666666}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
