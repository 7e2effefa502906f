id: syn-4181
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_B, length: 0.18726791440651425, volume: 0.08006640275826842,
  height: 0.7579365079365078}
- {id: 1, label: UNLABELED, length: 0.02623809705963877, volume: 0.0005107904482186184,
  height: 0.5877777777777777}
- {id: 2, label: LEG_A, length: 0.12862290654595954, volume: 0.073936917379645, height: 0.1163636363636363}
- {id: 3, label: BODY_LEGS, length: 0.24216134086077487, volume: 0.5586770527391137,
  height: 0.52}
- {id: 4, label: LEG_B, length: 0.14183931468988836, volume: 0.06282722513089005,
  height: 0.1307936507936508}
- {id: 5, label: BODY, length: 0.021402720475073606, volume: 0.024645639126548335,
  height: 0.8066666666666666}
- {id: 6, label: HEAD, length: 0.07636629064440129, volume: 0.10420125143659813, height: 0.9133333333333331}
- {id: 7, label: ARM_A, length: 0.17610141531774923, volume: 0.09513472098071767,
  height: 0.7412345679012345}
edges:
- [0, 1]
- [0, 5]
- [0, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
