id: syn-4618
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1365
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1365
nodes:
- {id: 0, label: LOWBODY, length: 0.09003358063157124, volume: 0.23628194741106281,
  height: 0.7391304347826086}
- {id: 1, label: LEG_B, length: 0.2151523880358685, volume: 0.19459379833542018, height: 0.304777241009125}
- {id: 2, label: LEG_A, length: 0.20085663477070495, volume: 0.17632761287471457,
  height: 0.38799898296465796}
- {id: 3, label: BODY, length: 0.032899143323944974, volume: 0.052883553067688, height: 0.8856682769726247}
- {id: 4, label: ARM_A, length: 0.19175491711633827, volume: 0.13014657140752744,
  height: 0.8067632850241547}
- {id: 5, label: HEAD, length: 0.07634115810253515, volume: 0.11659424025926199, height: 0.964251207729469}
- {id: 6, label: ARM_B, length: 0.15542332108892412, volume: 0.09133092730352803,
  height: 0.8772946859903383}
- {id: 7, label: UNLABELED, length: 0.019601606262383536, volume: 0.0005892317890550195,
  height: 0.7028985507246377}
- {id: 8, label: UNLABELED, length: 0.017937250667729346, volume: 0.0012521175517419166,
  height: 0.677536231884058}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [7, 8]
