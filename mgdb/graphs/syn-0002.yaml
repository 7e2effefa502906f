id: syn-0002
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: a_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.15725303423880138, volume: 0.09806694955209808,
  height: 0.7551351351351351}
- {id: 1, label: LEG_B, length: 0.2616089886347994, volume: 0.2508250825082508, height: 0.2596319723979298}
- {id: 2, label: BODY, length: 0.08320385550076742, volume: 0.21263554926921266, height: 0.6764705882352942}
- {id: 3, label: HEAD, length: 0.07862819588495776, volume: 0.10466760961810467, height: 0.9045045045045047}
- {id: 4, label: LEG_A, length: 0.26205289150187266, volume: 0.23872387238723872,
  height: 0.2596319723979298}
- {id: 5, label: ARM_A, length: 0.15725303423880135, volume: 0.09508093666509508,
  height: 0.7551351351351351}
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
