id: syn-3991
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 180
nodes:
- {id: 0, label: BODY_ARM, length: 0.13295080060978942, volume: 0.29320186818889465,
  height: 0.6981494832972843}
- {id: 1, label: HEAD_UPARM, length: 0.09537718376575731, volume: 0.14634146341463414,
  height: 0.9109589041095889}
- {id: 2, label: ARM_A, length: 0.18772983349204764, volume: 0.10275038920601973,
  height: 0.7191780821917809}
- {id: 3, label: LEG_A, length: 0.3024876139573627, volume: 0.23780487804878048, height: 0.25769307127258273}
- {id: 4, label: LEG_B, length: 0.281454568175043, volume: 0.219901401141671, height: 0.2877826038534358}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
