id: syn-0967
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.026434299535201582, volume: 0.0007181328545780969,
  height: 0.9876543209876543}
- {id: 1, label: ARM_B, length: 0.1808698789005249, volume: 0.10574506283662477, height: 0.8322440087145971}
- {id: 2, label: BODY, length: 0.07135092797655616, volume: 0.15816876122082585, height: 0.6181069958847736}
- {id: 3, label: LEG_B, length: 0.23492852043414886, volume: 0.27917414721723516,
  height: 0.26543209876543206}
- {id: 4, label: HEAD, length: 0.08137735417378435, volume: 0.12405745062836623, height: 0.8202160493827161}
- {id: 5, label: LEG_A, length: 0.19262094677289765, volume: 0.22190305206463193,
  height: 0.4122807017543861}
- {id: 6, label: ARM_A, length: 0.1452066949441691, volume: 0.10610412926391381, height: 0.6893827160493827}
- {id: 7, label: UNLABELED, length: 0.017822919748096883, volume: 0.0009874326750448832,
  height: 0.5493827160493827}
- {id: 8, label: UNLABELED, length: 0.011477078989709488, volume: 0.001615798922800718,
  height: 0.5555555555555556}
- {id: 9, label: UNLABELED, length: 0.01915812301696645, volume: 0.0006283662477558347,
  height: 0.5246913580246914}
- {id: 10, label: UNLABELED, length: 0.018753255507944704, volume: 0.0008976660682226212,
  height: 0.5246913580246914}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
- [8, 9]
- [8, 10]
- [9, 10]
