id: syn-3488
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.031262319536686796, volume: 0.009906182623390249,
  height: 0.6919104991394147}
- {id: 1, label: ARM_B, length: 0.12659802062040892, volume: 0.09527416817201796,
  height: 0.7891566265060241}
- {id: 2, label: LOWBODY, length: 0.04520985815696359, volume: 0.07487908630033216,
  height: 0.6437751004016065}
- {id: 3, label: LEG_B, length: 0.2400119232648826, volume: 0.2550550667210536, height: 0.2725517454433117}
- {id: 4, label: BODY, length: 0.07203999571143577, volume: 0.033273119282093123,
  height: 0.831797779352705}
- {id: 5, label: UNLABELED, length: 0.02252421673761726, volume: 0.008799021036070161,
  height: 0.708433734939759}
- {id: 6, label: LOWBODY, length: 0.03383403085486962, volume: 0.034788182506846926,
  height: 0.6882530120481929}
- {id: 7, label: LOWBODY, length: 0.030710911924679892, volume: 0.03950818716857993,
  height: 0.7366609294320138}
- {id: 8, label: UNLABELED, length: 0.01394753862027677, volume: 0.0029135831245265436,
  height: 0.8058902275769746}
- {id: 9, label: HEAD, length: 0.060802536242283496, volume: 0.12767321251675312,
  height: 0.9153949129852743}
- {id: 10, label: ARM_A, length: 0.12659802062040895, volume: 0.09317638832235885,
  height: 0.7891566265060241}
- {id: 11, label: LEG_A, length: 0.19646062770948625, volume: 0.22475380222597754,
  height: 0.4573532224134633}
edges:
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 7]
- [1, 8]
- [1, 10]
- [2, 3]
- [2, 6]
- [2, 7]
- [2, 11]
- [3, 11]
- [4, 8]
- [4, 9]
- [4, 10]
- [5, 6]
- [6, 7]
- [7, 8]
- [7, 10]
- [8, 9]
- [8, 10]
