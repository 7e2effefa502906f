id: syn-3794
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1350
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1350
nodes:
- {id: 0, label: ARM_A, length: 0.16396991987408735, volume: 0.10609803666623326,
  height: 0.6660879629629629}
- {id: 1, label: LEG_A, length: 0.32095514781835827, volume: 0.25627356650630606,
  height: 0.25996376811594196}
- {id: 2, label: BODY_ARM, length: 0.09976699162959266, volume: 0.19932388506046028,
  height: 0.6597222222222222}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.11944719489247334, volume: 0.19061240410869848,
  height: 0.875}
- {id: 4, label: LEG_B, length: 0.29586074578548843, volume: 0.24769210765830188,
  height: 0.2669753086419752}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
