# Caixa eletrônico do Banco Exemplo (dados fictícios). Formato: docs/dialogue-scripts.md.
service: Banco Exemplo
presenter: default
look: { logo: logos/banco.png, primary: "#0B5D3B", accent: "#FFD24A", background: "#E8EEEA" }
voice: { rate: 1.0 }
timeouts: { reprompt_s: 12, more_time_s: 30, reset_s: 60 }
data: data/banco-demo.yaml
start: inicio

nodes:
  inicio:
    say: "{saudacao}! Eu sou a Ana, do Banco Exemplo. Como posso ajudar?"
    options:
      - { key: 1, label: "Saldo", next: conta_saldo }
      - { key: 2, label: "Extrato", next: conta_extrato }
      - { key: 3, label: "Saque", next: saque_valor }
      - { key: 4, label: "Cartão bloqueado", next: cartao_cpf }
      - { key: 9, label: "Falar com um atendente", next: atendente }
    noinput:
      - "Escolha uma opção na tela ou no teclado."
      - "Se preferir, toque em Falar com um atendente."
    nomatch: "Essa opção não existe. Escolha uma das opções da tela."
    fail: atendente

  mais:
    say:
      - "Posso ajudar em mais alguma coisa?"
      - "Deseja fazer mais alguma operação?"
    options:
      - { key: 1, label: "Saldo", next: conta_saldo }
      - { key: 2, label: "Extrato", next: conta_extrato }
      - { key: 3, label: "Saque", next: saque_valor }
      - { key: 4, label: "Cartão bloqueado", next: cartao_cpf }
      - { key: 9, label: "Falar com um atendente", next: atendente }
      - { key: 0, label: "Encerrar", next: despedida }
    noinput: "Escolha uma opção, ou toque em Encerrar."
    fail: despedida

  conta_saldo:
    ask: { slot: conta, kind: digits, length: 6, secret: true, confirm: true }
    say: "Digite o número da sua conta, com seis dígitos, e confirme."
    noinput:
      - "Estou aguardando o número da conta."
      - "Se precisar, um atendente pode ajudar."
    nomatch:
      - "O número da conta tem seis dígitos. Tente de novo."
      - "Confira o número no seu cartão e digite os seis dígitos."
    fail: atendente
    next: saldo

  saldo:
    say: "O saldo disponível na conta {conta} é de {saldo:money}."
    next: mais

  conta_extrato:
    ask: { slot: conta, kind: digits, length: 6, secret: true }
    say: "Digite o número da sua conta, com seis dígitos."
    noinput: "Estou aguardando o número da conta."
    nomatch: "O número da conta tem seis dígitos. Tente de novo."
    fail: atendente
    next: extrato

  extrato:
    say: >-
      Estes são os últimos lançamentos da conta {conta}.
      Em {data1:date}, {desc1}, {valor1:money}.
      Em {data2:date}, {desc2}, {valor2:money}.
      Em {data3:date}, {desc3}, {valor3:money}.
    next: mais

  saque_valor:
    ask: { slot: valor, kind: digits, min: 20, max: 1000 }
    say: "Digite o valor do saque em reais, de vinte a mil, e confirme."
    noinput: "Estou aguardando o valor do saque."
    nomatch:
      - "O valor precisa ser de vinte a mil reais."
      - "Digite só os números, por exemplo, 150."
    next: saque_notas

  saque_notas:
    say: "Para sacar {valor:money}, insira o cartão e digite a sua senha no teclado."
    next: saque_retirada

  saque_retirada:
    say: "As notas vão sair na abertura abaixo da tela. Confira o dinheiro antes de sair."
    next: mais

  cartao_cpf:
    ask: { slot: cpf, kind: cpf, secret: true }
    say: "Para localizar o cartão, digite o CPF do titular, só os números."
    noinput: "Estou aguardando o CPF."
    nomatch:
      - "Esse CPF não é válido. Confira os números e digite de novo."
      - "O CPF tem onze dígitos. Se precisar, um atendente pode ajudar."
    fail: atendente
    next: cartao_bloqueado

  cartao_bloqueado:
    say: >-
      Encontrei o cartão do CPF {cpf}. Ele foi bloqueado depois de três tentativas com a senha
      errada. Por segurança, só um atendente pode liberar o cartão.
    options:
      - { key: 1, label: "Falar com um atendente", next: atendente }
      - { key: 2, label: "Voltar ao início", next: mais }

  atendente:
    handoff: true
    say: "Vou chamar um atendente. Aguarde um momento, por favor."

  despedida:
    end: true
    say: "Obrigada por usar o Banco Exemplo. Tenha um ótimo dia!"
