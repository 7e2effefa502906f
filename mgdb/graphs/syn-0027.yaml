id: syn-0027
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1807083038430031, volume: 0.07719354323158063, height: 0.7981481481481483}
- {id: 1, label: BODY, length: 0.01875585487099685, volume: 0.03707847211123541, height: 0.7847222222222222}
- {id: 2, label: HEAD, length: 0.0789245252776902, volume: 0.11970592935911778, height: 0.9027777777777778}
- {id: 3, label: LOWBODY, length: 0.07593055731082762, volume: 0.18651110755953332,
  height: 0.6729497354497354}
- {id: 4, label: ARM_A, length: 0.16559972766638026, volume: 0.10420329231260987,
  height: 0.8026819923371648}
- {id: 5, label: LEG_B, length: 0.23973977561161075, volume: 0.24212881572638645,
  height: 0.29177433247200685}
- {id: 6, label: LEG_A, length: 0.24034125541949122, volume: 0.2331788396995365, height: 0.27220117845117836}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
