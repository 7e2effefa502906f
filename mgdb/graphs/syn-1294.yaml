id: syn-1294
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17834484749577556, volume: 0.10289389067524114,
  height: 0.8518518518518519}
- {id: 1, label: LEG_B, length: 0.24215190873676348, volume: 0.24021972132904607,
  height: 0.25018896447467875}
- {id: 2, label: BODY, length: 0.08463675364745837, volume: 0.2207931404072883, height: 0.6488340192043895}
- {id: 3, label: HEAD, length: 0.07173867200630353, volume: 0.11294212218649516, height: 0.8633744855967077}
- {id: 4, label: LEG_A, length: 0.23864122845758148, volume: 0.2297695605573419, height: 0.25018896447467875}
- {id: 5, label: ARM_A, length: 0.1844865896561176, volume: 0.09338156484458734, height: 0.697331740342493}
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
