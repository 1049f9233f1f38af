<!-- expect: 4: include '/etc/passwd' lies outside the diagram's directory and the library path; pass -I DIR to allow its directory -->
<diagram name="an include by absolute path">
  <block type="Constant" name="c"><param name="value">1</param></block>
  <include href="/etc/passwd"/>
</diagram>
