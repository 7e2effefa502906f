id: syn-0003
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17262319087602965, volume: 0.09993724505804831,
  height: 0.832549019607843}
- {id: 1, label: LEG_B, length: 0.2511125474319746, volume: 0.250392218387198, height: 0.22603254067584475}
- {id: 2, label: BODY, length: 0.07986549781791537, volume: 0.20724819579541887, height: 0.5889273356401384}
- {id: 3, label: HEAD, length: 0.0754734257094468, volume: 0.10762472544712895, height: 0.787450980392157}
- {id: 4, label: LEG_A, length: 0.2515386397476279, volume: 0.23831189206149983, height: 0.22603254067584475}
- {id: 5, label: ARM_A, length: 0.16938669841700563, volume: 0.096485723250706, height: 0.832549019607843}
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
