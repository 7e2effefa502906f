id: syn-4235
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 810
nodes:
- {id: 0, label: ARM_B, length: 0.18341193936400854, volume: 0.10343945786983762,
  height: 0.659915611814346}
- {id: 1, label: LEG_B, length: 0.23499910765539492, volume: 0.16724204065976217,
  height: 0.2359855334538879}
- {id: 2, label: BODY, length: 0.14611692945595578, volume: 0.3066104078762307, height: 0.6334617501375894}
- {id: 3, label: HEAD_UPARM, length: 0.09286369769038834, volume: 0.15483953458637004,
  height: 0.8979895755770663}
- {id: 4, label: LEG_A, length: 0.21714465229741292, volume: 0.16302263137706177,
  height: 0.2933092224231464}
- {id: 5, label: ARM_A, length: 0.1254636735368394, volume: 0.10484592763073775, height: 0.6616800920598388}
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
