id: syn-4172
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.15911410433721473, volume: 0.10471136422469582,
  height: 0.6631274131274132}
- {id: 1, label: LEG_B, length: 0.24261033359784606, volume: 0.23194408490810248,
  height: 0.27702702702702703}
- {id: 2, label: BODY, length: 0.0887900777954327, volume: 0.1969971524721719, height: 0.65625}
- {id: 3, label: HEAD, length: 0.08856942117956366, volume: 0.1256795236862542, height: 0.8910969793322733}
- {id: 4, label: LEG_A, length: 0.2411894908752638, volume: 0.24009836914315297, height: 0.26719901719901723}
- {id: 5, label: ARM_A, length: 0.17972657221467916, volume: 0.10056950556562257,
  height: 0.6387387387387387}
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
