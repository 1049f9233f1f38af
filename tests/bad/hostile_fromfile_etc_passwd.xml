<!-- expect: 4: block 'w': parameter 'file': file '/etc/passwd' lies outside the diagram's directory and the library path; pass -I DIR to allow its directory -->
<diagram name="FromFile reading outside the tree">
  <block type="FromFile" name="w">
    <param name="file">/etc/passwd</param>
  </block>
</diagram>
