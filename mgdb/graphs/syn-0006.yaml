id: syn-0006
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17796382845483494, volume: 0.09803921568627451,
  height: 0.8688322368421052}
- {id: 1, label: LEG_B, length: 0.25527603968656304, volume: 0.25035294117647056,
  height: 0.2527995520716685}
- {id: 2, label: BODY, length: 0.08073993775089372, volume: 0.21066666666666667, height: 0.6586687306501549}
- {id: 3, label: HEAD, length: 0.0767947423353282, volume: 0.10588235294117647, height: 0.8807017543859651}
- {id: 4, label: LEG_A, length: 0.2557091966912337, volume: 0.23827450980392154, height: 0.2527995520716685}
- {id: 5, label: ARM_A, length: 0.1535162550811464, volume: 0.09678431372549019, height: 0.7352631578947368}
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
