id: syn-0968
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02684672123072293, volume: 0.0007195538765965102,
  height: 0.9876543209876543}
- {id: 1, label: ARM_B, length: 0.18369176801567094, volume: 0.10712358337830546,
  height: 0.8322440087145971}
- {id: 2, label: LEG_B, length: 0.19874942701829781, volume: 0.22504047490555856,
  height: 0.4122807017543861}
- {id: 3, label: BODY, length: 0.07246412829623654, volume: 0.1583917970858068, height: 0.6181069958847738}
- {id: 4, label: LEG_A, length: 0.2410930447098961, volume: 0.277118186724231, height: 0.260047281323877}
- {id: 5, label: HEAD, length: 0.08264698442597623, volume: 0.12430293218204713, height: 0.8202160493827161}
- {id: 6, label: ARM_A, length: 0.15600506340814363, volume: 0.10541464292138876,
  height: 0.6790123456790125}
- {id: 7, label: UNLABELED, length: 0.019457023525646176, volume: 0.0009893865803202015,
  height: 0.5246913580246914}
- {id: 8, label: UNLABELED, length: 0.0190458393694097, volume: 0.0008994423457456378,
  height: 0.5246913580246914}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
