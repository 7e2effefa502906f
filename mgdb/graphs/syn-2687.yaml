id: syn-2687
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1893344387113191, volume: 0.09478724561976275, height: 0.8623417721518986}
- {id: 1, label: BODY, length: 0.08213051228667997, volume: 0.1808684296441397, height: 0.7033227848101266}
- {id: 2, label: HEAD, length: 0.07000693909167553, volume: 0.11687887691805417, height: 0.9105485232067511}
- {id: 3, label: LEG_B, length: 0.2632657872970347, volume: 0.29927086734138636, height: 0.29205983889528186}
- {id: 4, label: ARM_A, length: 0.18684824424110802, volume: 0.09184894983132004,
  height: 0.8620253164556961}
- {id: 5, label: LEG_A, length: 0.2084140783721825, volume: 0.21634563064533677, height: 0.46921749136938995}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
