id: syn-4091
topology: ARM+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 270
nodes:
- {id: 0, label: LEG_B, length: 0.23214712039157415, volume: 0.18806277334705426,
  height: 0.6373983739837399}
- {id: 1, label: LOWBODY, length: 0.08897282751862201, volume: 0.1847182917417031,
  height: 0.6655228758169935}
- {id: 2, label: BODY, length: 0.022615168044427068, volume: 0.019552354000514537,
  height: 0.8055555555555556}
- {id: 3, label: HEAD, length: 0.0652272353341225, volume: 0.10946745562130178, height: 0.9166666666666666}
- {id: 4, label: LEG_A, length: 0.2291298835823871, volume: 0.16979675842552097, height: 0.23300264550264546}
- {id: 5, label: LEG_A, length: 0.21410178490346501, volume: 0.16992539233341908,
  height: 0.2652046783625731}
- {id: 6, label: ARM_A, length: 0.1478059802254022, volume: 0.15847697453048623, height: 0.6834362139917697}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
