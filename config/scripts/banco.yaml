# Caixa eletrônico do Banco Exemplo (dados fictícios). Formato: docs/dialogue-scripts.md.
service: Banco Exemplo
presenter: default
look: { logo: logos/banco.png, primary: "#0B5D3B", accent: "#FFD24A", background: "#E8EEEA" }
voice: { rate: 1.0 }
timeouts: { reprompt_s: 12, more_time_s: 30, reset_s: 60 }
# Without a host in kiosk.conf, the calls are answered from the demo data (docs/host-api.md).
data: data/banco-demo.yaml
lists:
  lancamentos: { item: "em {data:day_month}, {descricao}, {valor:money}", say_at_most: 3 }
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
    noinput: "Escolha uma opção na tela ou no teclado. Se preferir, toque em Falar com um atendente."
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
    noinput: "Estou aguardando o número da conta. Se precisar, um atendente pode ajudar."
    nomatch:
      - "O número da conta tem seis dígitos. Tente de novo."
      - "Confira o número no seu cartão e digite os seis dígitos."
    fail: atendente
    next: consulta_saldo

  consulta_saldo:
    say: "Vou consultar o saldo."
    call: { service: saldo, send: [conta], receive: [saldo], idempotent: true }
    next: saldo
    on: { conta_nao_encontrada: conta_nao_encontrada, error: sistema_fora }

  saldo:
    say: "O saldo disponível na conta {conta} é de {saldo:money}."
    next: mais

  conta_nao_encontrada:
    say: "Não encontrei a conta {conta}. Confira o número no seu cartão."
    options:
      - { key: 1, label: "Digitar de novo", next: conta_saldo }
      - { key: 9, label: "Falar com um atendente", next: atendente }
      - { key: 0, label: "Voltar ao início", next: mais }

  sistema_fora:
    say: "O sistema do banco não respondeu agora. Tente de novo em alguns minutos."
    options:
      - { key: 1, label: "Tentar de novo", next: consulta_saldo }
      - { key: 9, label: "Falar com um atendente", next: atendente }
      - { key: 0, label: "Voltar ao início", next: mais }

  conta_extrato:
    ask: { slot: conta, kind: digits, length: 6, secret: true }
    say: "Digite o número da sua conta, com seis dígitos."
    noinput: "Estou aguardando o número da conta."
    nomatch: "O número da conta tem seis dígitos. Tente de novo."
    fail: atendente
    next: consulta_extrato

  consulta_extrato:
    say: "Vou buscar os lançamentos."
    call: { service: extrato, send: [conta], receive: [lancamentos], idempotent: true }
    next: extrato
    on: { sem_lancamentos: extrato_vazio }

  extrato:
    say: "Os últimos lançamentos da conta {conta} são: {lancamentos:list}."
    next: mais

  extrato_vazio:
    say: "A conta {conta} não tem lançamentos nos últimos trinta dias."
    next: mais

  saque_valor:
    ask: { slot: valor, kind: digits, min: 20, max: 1000 }
    say: "Digite o valor do saque em reais, de vinte a mil, e confirme."
    noinput: "Estou aguardando o valor do saque."
    nomatch:
      - "O valor precisa ser de vinte a mil reais."
      - "Digite só os números, por exemplo, 150."
    next: saque_autorizacao

  saque_autorizacao:
    say: "Vou autorizar o saque de {valor:money}."
    # the account is debited: Cancelar is greyed until the host answers
    call: { service: saque, send: [valor], cancel: false }
    wait_say: "Um momento, a autorização está a caminho."
    next: saque_retirada
    on: { saldo_insuficiente: saque_negado }

  saque_negado:
    say: "O saldo não é suficiente para sacar {valor:money}. Escolha um valor menor."
    options:
      - { key: 1, label: "Outro valor", next: saque_valor }
      - { key: 0, label: "Voltar ao início", next: mais }

  saque_retirada:
    say: "As notas vão sair na abertura abaixo da tela. Retire o dinheiro."
    wait: { service: notas_retiradas, timeout_s: 45, cancel: false }
    next: saque_fim
    on: { notas_recolhidas: saque_recolhido }

  saque_fim:
    say: "Pronto. Confira o dinheiro antes de sair."
    next: mais

  saque_recolhido:
    say: "As notas não foram retiradas e voltaram para o caixa. O valor não saiu da sua conta."
    next: mais

  cartao_cpf:
    ask: { slot: cpf, kind: cpf, secret: true }
    say: "Para localizar o cartão, digite o CPF do titular, só os números."
    noinput: "Estou aguardando o CPF."
    nomatch:
      - "Esse CPF não é válido. Confira os números e digite de novo."
      - "O CPF tem onze dígitos. Se precisar, um atendente pode ajudar."
    fail: atendente
    next: consulta_cartao

  consulta_cartao:
    say: "Vou localizar o cartão."
    call: { service: cartao, send: [cpf], idempotent: true }
    next: cartao_bloqueado
    on: { nao_encontrado: cartao_nao_encontrado }

  cartao_nao_encontrado:
    say: "Não encontrei cartão para o CPF {cpf}. Um atendente pode verificar para você."
    options:
      - { key: 1, label: "Falar com um atendente", next: atendente }
      - { key: 2, label: "Voltar ao início", next: mais }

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
