<parameters name="a Beaver data file whose GM1 lost Jyz (9 numbers, not 10)">
  <!-- cbar b S Ix Iy Iz Jxy Jxz m -->

  <param name="GM1">1.5875 14.63 23.23 5368.39 6928.93 11158.75 0 117.64 2288.231</param>
</parameters>
