id: syn-0970
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.026855655721792607, volume: 0.000708215297450425,
  height: 0.9876543209876543}
- {id: 1, label: ARM_B, length: 0.18375289996719696, volume: 0.10543555240793202,
  height: 0.8322440087145971}
- {id: 2, label: LEG_B, length: 0.20719494676015296, volume: 0.23362252124645894,
  height: 0.37528577960676734}
- {id: 3, label: BODY, length: 0.07465591181487287, volume: 0.17829320113314448, height: 0.6175582990397804}
- {id: 4, label: HEAD, length: 0.08267448904145398, volume: 0.12234419263456092, height: 0.8202160493827161}
- {id: 5, label: LEG_A, length: 0.23029343886171147, volume: 0.25336402266288954,
  height: 0.24837677183356185}
- {id: 6, label: ARM_A, length: 0.1560569813251908, volume: 0.10437322946175638, height: 0.6790123456790125}
- {id: 7, label: UNLABELED, length: 0.019463498752227436, volume: 0.0009737960339943343,
  height: 0.5246913580246914}
- {id: 8, label: UNLABELED, length: 0.01905217775540096, volume: 0.0008852691218130314,
  height: 0.5246913580246914}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
