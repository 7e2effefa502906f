id: syn-0005
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1533087438981586, volume: 0.09346528432296575, height: 0.6497674418604651}
- {id: 1, label: LEG_B, length: 0.25504719596801634, volume: 0.2507068803016022, height: 0.22340425531914887}
- {id: 2, label: BODY, length: 0.08483687281933491, volume: 0.2139491046182846, height: 0.5820793433652531}
- {id: 3, label: HEAD, length: 0.0766560086070942, volume: 0.10634621426327362, height: 0.778294573643411}
- {id: 4, label: LEG_A, length: 0.25547996466652323, volume: 0.2386113729186302, height: 0.22340425531914887}
- {id: 5, label: ARM_A, length: 0.17467121404087269, volume: 0.09692114357524348,
  height: 0.8375843960990247}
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
