id: syn-2201
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.20396905432781587, volume: 0.10181525398916703,
  height: 0.8091728091728093}
- {id: 1, label: LEG_B, length: 0.2123575330285504, volume: 0.2646025472112429, height: 0.22724039829302986}
- {id: 2, label: BODY, length: 0.06958749377906101, volume: 0.15078319426145512, height: 0.48738738738738735}
- {id: 3, label: HEAD, length: 0.0914228470997459, volume: 0.12077294685990338, height: 0.715421303656598}
- {id: 4, label: LEG_A, length: 0.21542187801621013, volume: 0.26057678231591275,
  height: 0.22461650840029215}
- {id: 5, label: ARM_A, length: 0.2072411937486167, volume: 0.10144927536231885, height: 0.8091728091728093}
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
