id: syn-4155
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 690
nodes:
- {id: 0, label: HEAD, length: 0.071736040695127, volume: 0.11006165551620097, height: 0.9605034722222223}
- {id: 1, label: BODY, length: 0.022258199753512696, volume: 0.031221303948576674,
  height: 0.8515625}
- {id: 2, label: ARM_A, length: 0.16198758600117472, volume: 0.09130263675718221,
  height: 0.9459876543209877}
- {id: 3, label: ARM_B, length: 0.1901744740405647, volume: 0.10901219992129083, height: 0.7350260416666666}
- {id: 4, label: LOWBODY, length: 0.06903411500178697, volume: 0.15164633346451528,
  height: 0.7348484848484848}
- {id: 5, label: LEG_A, length: 0.24298173109092913, volume: 0.2462285189557917, height: 0.46651785714285715}
- {id: 6, label: LEG_B, length: 0.24182785341690488, volume: 0.26052735143644234,
  height: 0.3309659090909091}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
